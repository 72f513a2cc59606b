// docs/protocol.md and the driver agree: every command of its table is accepted
// and answered as it says, every refusal it lists is answered with its exact
// line, and the driver knows no command the doc does not list.
#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/sim/robot_commands.h"
#include "tests/sim/sim_test_util.h"

namespace amloc {
namespace {

// Returns the lines of the protocol document.
std::vector<std::string> DocLines() {
  std::ifstream in(AMLOC_PROTOCOL_DOC);
  REQUIRE(in);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Returns the cells of the table rows `| `a` | `b` |` after `heading_cell` (a header
// cell of the table), each row's backticked cells in order.
std::vector<std::vector<std::string>> TableRows(const std::vector<std::string>& lines,
                                                const std::string& heading_cell) {
  std::vector<std::vector<std::string>> rows;
  bool in_table = false;
  const std::regex code("`([^`]*)`");
  for (const std::string& line : lines) {
    if (line.rfind("| " + heading_cell + " |", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    if (line.empty() || line[0] != '|') break;
    std::vector<std::string> cells;
    for (std::sregex_iterator it(line.begin(), line.end(), code), end; it != end; ++it)
      cells.push_back((*it)[1]);
    if (!cells.empty()) rows.push_back(cells);
  }
  return rows;
}

std::unique_ptr<RobotSimulator> Simulator() {
  SimConfig config;
  config.start = Pose2{5, 2.25, 0};
  auto sim = RobotSimulator::Create(test::RepoMap("corridor"), config);
  REQUIRE(sim.ok());
  return std::move(sim).value();
}

TEST_CASE("Every command of docs/protocol.md is answered as the doc says") {
  const std::vector<std::string> doc = DocLines();
  const auto commands = TableRows(doc, "command");
  REQUIRE(commands.size() == 5);
  // A value for each argument the table names.
  const std::map<std::string, std::string> values = {
      {"k", "3"}, {"ahead", "1.5"}, {"left", "-0.5"}, {"v", "0.2"}, {"w", "0.1"}};
  auto sim = Simulator();
  int line = 0;
  std::vector<std::string> names;
  for (const std::vector<std::string>& row : commands) {
    std::istringstream words(row[0]);
    std::string name, word, sent;
    words >> name;
    sent = name;
    while (words >> word) {
      INFO(row[0] << ": an argument the test has no value for");
      REQUIRE(values.count(word) == 1);
      sent += " " + values.at(word);
    }
    names.push_back(name);
    const std::string reply = AnswerRobotCommand(sent, ++line, *sim);
    INFO(sent << " -> " << reply);
    CHECK(reply.rfind(name == "PING" ? "# PONG " : "# OK " + name, 0) == 0);
  }
  // The driver knows exactly these: its unknown-command reply lists them.
  std::string listed;
  for (const std::string& name : names) listed += (listed.empty() ? "" : ", ") + name;
  CHECK(AnswerRobotCommand("FLY", 1, *sim).find("(" + listed + ")") != std::string::npos);
}

TEST_CASE("Every refusal of docs/protocol.md is answered with its exact line") {
  const auto refusals = TableRows(DocLines(), "sent");
  REQUIRE(refusals.size() >= 5);
  auto sim = Simulator();
  int line = 0;
  for (const std::vector<std::string>& row : refusals) {
    REQUIRE(row.size() == 2);
    const std::string reply = AnswerRobotCommand(row[0], ++line, *sim);
    const std::string want =
        std::regex_replace(row[1], std::regex("client:N:"), "client:" + std::to_string(line) + ":");
    CHECK(reply == want);
  }
}

}  // namespace
}  // namespace amloc
