// ROS map_server maps: a YAML description plus a PGM or PNG image.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/map/image_reader.h"
#include "engine/map/map_loader.h"

namespace amloc {
namespace {

enum class MapMode { kTrinary, kScale, kRaw };

// Where a YAML field sits, for error messages (1-based line, 0 when unknown).
int LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

// Returns the 1-based line of `key` in the mapping `root`, or 0 when absent.
int LineOfKey(const YAML::Node& root, const std::string& key) {
  for (const auto& entry : root) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return LineOf(entry.first);
  }
  return 0;
}

// Reads the YAML fields of a map_server description, remembering the file name so
// every error can name it. Errors about a field carry the line of its key.
class FieldReader {
 public:
  FieldReader(std::string file, YAML::Node root) : file_(std::move(file)), root_(std::move(root)) {}

  // Returns the line of field `key` (0 when absent).
  int Line(const std::string& key) const { return LineOfKey(root_, key); }

  // Returns an error located at field `key`.
  Error FieldError(const std::string& key, const std::string& message) const {
    return MakeError(file_, Line(key), key, message);
  }

  // Returns the field's node, or an error when it is absent or empty.
  Result<YAML::Node> Required(const std::string& key) const {
    const YAML::Node node = root_[key];
    if (!node.IsDefined()) return MakeError(file_, 0, key, "required field is missing");
    if (node.IsNull()) return FieldError(key, "required field has no value");
    return node;
  }

  // Returns whether the field is present with a value.
  bool Has(const std::string& key) const {
    const YAML::Node node = root_[key];
    return node.IsDefined() && !node.IsNull();
  }

  // Returns the scalar `node` as a finite number, or an error at `line` naming `field`.
  Result<double> Number(const YAML::Node& node, const std::string& field, int line) const {
    if (!node.IsScalar()) return MakeError(file_, line, field, "must be a number");
    double value = 0;
    if (!YAML::convert<double>::decode(node, value)) {
      return MakeError(file_, line, field, "must be a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) {
      return MakeError(file_, line, field, "must be finite, got " + node.Scalar());
    }
    return value;
  }

  // Returns the required numeric field `key`.
  Result<double> RequiredNumber(const std::string& key) const {
    Result<YAML::Node> node = Required(key);
    if (!node.ok()) return node.error();
    return Number(node.value(), key, Line(key));
  }

 private:
  std::string file_;
  YAML::Node root_;
};

// Returns the occupancy state of one image pixel under the map_server rules.
CellState Classify(const Image& image, int col, int row, MapMode mode, bool negate,
                   double occupied_thresh, double free_thresh) {
  const int color_channels = image.has_alpha() ? image.channels - 1 : image.channels;
  double sum = 0;
  for (int c = 0; c < color_channels; ++c) sum += image.At(col, row, c);
  const double v = sum / color_channels;
  if (mode == MapMode::kRaw) {
    // The value is the occupancy in percent (as map_server publishes it); above
    // 100 (255 in particular) is unknown. Negation and alpha do not apply.
    if (v > 100) return CellState::kUnknown;
    const double p = v / 100.0;
    if (p > occupied_thresh) return CellState::kOccupied;
    if (p < free_thresh) return CellState::kFree;
    return CellState::kUnknown;
  }
  if (image.has_alpha() && image.At(col, row, image.channels - 1) == 0) {
    return CellState::kUnknown;  // Transparent.
  }
  const double p = negate ? v / 255.0 : (255.0 - v) / 255.0;
  if (p > occupied_thresh) return CellState::kOccupied;
  if (p < free_thresh) return CellState::kFree;
  // In scale mode map_server keeps an intermediate probability; with three states
  // it is unknown, as in trinary mode.
  return CellState::kUnknown;
}

}  // namespace

Result<OccupancyMap> LoadRosMap(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    return MakeError(yaml_path, 0, "", "cannot open map description");
  } catch (const YAML::ParserException& e) {
    return MakeError(yaml_path, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                     "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    return MakeError(yaml_path, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                     std::string("cannot read YAML: ") + e.what());
  }
  if (!root.IsMap()) {
    return MakeError(yaml_path, LineOf(root), "",
                     "expected a mapping of map_server fields (image, resolution, origin, …)");
  }
  try {
    const FieldReader fields(yaml_path, root);

    // image
    Result<YAML::Node> image_node = fields.Required("image");
    if (!image_node.ok()) return image_node.error();
    if (!image_node.value().IsScalar() || image_node.value().Scalar().empty()) {
      return fields.FieldError("image", "must be a file name");
    }
    const int image_line = fields.Line("image");
    std::filesystem::path image_path(image_node.value().Scalar());
    if (image_path.is_relative()) {
      image_path = std::filesystem::path(yaml_path).parent_path() / image_path;
    }

    // resolution
    Result<double> resolution = fields.RequiredNumber("resolution");
    if (!resolution.ok()) return resolution.error();
    if (resolution.value() <= 0) {
      return fields.FieldError("resolution",
                               "must be positive, got " + root["resolution"].Scalar());
    }

    // origin [x, y, yaw]
    Result<YAML::Node> origin_node = fields.Required("origin");
    if (!origin_node.ok()) return origin_node.error();
    const YAML::Node& origin = origin_node.value();
    if (!origin.IsSequence() || origin.size() != 3) {
      return fields.FieldError("origin", "must be a list of three numbers [x, y, yaw]");
    }
    double origin_values[3];
    for (int i = 0; i < 3; ++i) {
      const int line = LineOf(origin[i]) > 0 ? LineOf(origin[i]) : fields.Line("origin");
      Result<double> v = fields.Number(origin[i], "origin", line);
      if (!v.ok()) return v.error();
      origin_values[i] = v.value();
    }

    // thresholds
    Result<double> occupied_thresh = fields.RequiredNumber("occupied_thresh");
    if (!occupied_thresh.ok()) return occupied_thresh.error();
    Result<double> free_thresh = fields.RequiredNumber("free_thresh");
    if (!free_thresh.ok()) return free_thresh.error();
    for (const char* key : {"occupied_thresh", "free_thresh"}) {
      const double v = root[key].as<double>();
      if (v < 0 || v > 1) {
        return fields.FieldError(key, "must be within [0, 1], got " + root[key].Scalar());
      }
    }
    if (free_thresh.value() >= occupied_thresh.value()) {
      return fields.FieldError("free_thresh", "must be less than occupied_thresh (" +
                                                  root["occupied_thresh"].Scalar() + "), got " +
                                                  root["free_thresh"].Scalar());
    }

    // negate: 0/1 or a boolean; default 0.
    bool negate = false;
    if (fields.Has("negate")) {
      const YAML::Node node = root["negate"];
      int as_int = 0;
      bool as_bool = false;
      if (node.IsScalar() && YAML::convert<int>::decode(node, as_int) &&
          (as_int == 0 || as_int == 1)) {
        negate = as_int == 1;
      } else if (node.IsScalar() && YAML::convert<bool>::decode(node, as_bool)) {
        negate = as_bool;
      } else {
        return fields.FieldError(
            "negate", "must be 0, 1, true or false, got '" +
                          (node.IsScalar() ? node.Scalar() : std::string("a non-scalar")) + "'");
      }
    }

    // mode: trinary (default), scale, raw.
    MapMode mode = MapMode::kTrinary;
    if (fields.Has("mode")) {
      const YAML::Node node = root["mode"];
      const std::string name = node.IsScalar() ? node.Scalar() : "";
      if (name == "trinary") {
        mode = MapMode::kTrinary;
      } else if (name == "scale") {
        mode = MapMode::kScale;
      } else if (name == "raw") {
        mode = MapMode::kRaw;
      } else {
        return fields.FieldError("mode", "must be trinary, scale or raw, got '" + name + "'");
      }
    }

    Result<Image> image = ReadImage(image_path.string());
    if (!image.ok()) {
      return MakeError(yaml_path, image_line, "image", image.error().ToString());
    }

    OccupancyMap map;
    map.width = image.value().width;
    map.height = image.value().height;
    map.resolution = resolution.value();
    map.origin_x = origin_values[0];
    map.origin_y = origin_values[1];
    map.origin_yaw = origin_values[2];
    map.source = yaml_path;
    map.cells.resize(static_cast<std::size_t>(map.width) * map.height);
    for (int row = 0; row < map.height; ++row) {
      const int image_row = map.height - 1 - row;  // The top image row is the highest y.
      for (int col = 0; col < map.width; ++col) {
        map.cells[static_cast<std::size_t>(row) * map.width + col] =
            Classify(image.value(), col, image_row, mode, negate, occupied_thresh.value(),
                     free_thresh.value());
      }
    }
    return map;
  } catch (const YAML::Exception& e) {
    return MakeError(yaml_path, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                     std::string("cannot read YAML: ") + e.what());
  }
}

}  // namespace amloc
