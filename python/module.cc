// The Python module `amloc` (pybind11): load a map and build the world, step a
// filter by hand from a log or from arrays, read and write its belief as a
// NumPy array without copying, compute expected entropies by each method, and run
// `localize` as a function returning its summary. See python/README.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/app/localize_run.h"
#include "engine/registry/backend_registry.h"
#include "python/py_world.h"

namespace py = pybind11;

namespace amloc::python {
namespace {

using PoseTuple = std::array<double, 3>;

Pose2 PoseOf(const PoseTuple& p) { return Pose2{p[0], p[1], p[2]}; }
PoseTuple TupleOf(const Pose2& p) { return {p.x, p.y, p.theta}; }

py::dict CountsDict(const ReadingCounts& c) {
  py::dict d;
  d["used"] = c.used;
  d["not_finite"] = c.not_finite;
  d["non_positive"] = c.non_positive;
  d["beyond_max"] = c.beyond_max;
  return d;
}

// Returns the sensor named `name` ("sonar" or "laser").
SensorKind SensorOf(const std::string& name) {
  if (name == "sonar") return SensorKind::kSonar;
  if (name == "laser") return SensorKind::kLaser;
  Raise(MakeError("", 0, "sensor", "expected sonar or laser, got '" + name + "'"));
}

// Returns the world options of the keyword arguments World() and localize() share.
WorldOptions WorldOptionsOf(const std::string& map, const std::string& sensor, double xy_res,
                            int angles, const std::string& backend, int threads,
                            const std::string& representation) {
  WorldOptions o;
  o.map_path = map;
  o.sensor = SensorOf(sensor);
  if (!(xy_res > 0)) Raise(MakeError("", 0, "xy_res", "must be > 0 m"));
  if (angles < 1 || angles > 36000) Raise(MakeError("", 0, "angles", "must be in [1, 36000]"));
  o.xy_res = xy_res;
  o.angles = angles;
  o.backend.kind = ValueOrRaise(ParseBackendKind(backend));
  o.backend.threads = threads;
  o.representation =
      ValueOrRaise(ParseName(representation, kRepresentationNames, "representation"));
  return o;
}

// Returns a NumPy view (nθ, ny, nx) of `belief`, no copy, kept alive by `owner`.
py::array BeliefView(const Belief& belief, py::handle owner, bool writable) {
  const GridGeometry& g = belief.geometry();
  const py::ssize_t f = sizeof(float);
  py::array view(py::dtype::of<float>(), {g.ntheta(), g.ny(), g.nx()},
                 {static_cast<py::ssize_t>(g.slice_stride()) * f,
                  static_cast<py::ssize_t>(g.row_stride()) * f, f},
                 belief.data(), owner);
  if (!writable) view.attr("setflags")(py::arg("write") = false);
  return view;
}

// `with filter.edit_belief() as b:` a writable view of the belief for the
// block; leaving it, the filter normalises the belief and takes it up, and the
// view turns read-only.
class BeliefEdit {
 public:
  explicit BeliefEdit(py::object filter) : filter_(std::move(filter)) {}

  // Starts the edit; returns the writable view.
  py::object Enter() {
    view_ = BeliefView(filter_.cast<PyFilter&>().BeginBeliefEdit(), filter_, true);
    return view_;
  }
  // Ends the edit (whether the block raised or not).
  void Exit() {
    if (!view_) return;
    view_.attr("setflags")(py::arg("write") = false);
    view_ = py::object();
    filter_.cast<PyFilter&>().EndBeliefEdit();
  }

 private:
  py::object filter_;
  py::object view_;  // null outside the block
};

// Returns the scans of `kind` in the log at `path`; malformed lines are skipped.
std::vector<ScanEvent> ReadLog(const std::string& path, const std::string& sensor,
                               const std::string& format) {
  LogFormat f = LogFormat::kAuto;
  if (format == "carmen") {
    f = LogFormat::kCarmen;
  } else if (format == "wean") {
    f = LogFormat::kWean;
  } else if (format != "auto") {
    Raise(MakeError("", 0, "format", "expected auto, carmen or wean, got '" + format + "'"));
  }
  ScanReader reader = ValueOrRaise(ScanReader::Open(path, f, SensorOf(sensor)));
  std::vector<ScanEvent> scans;
  for (;;) {
    Result<std::optional<ScanEvent>> next = reader.Next();
    if (!reader.format_verdict().ok()) Raise(reader.format_verdict().error());
    if (!next.ok()) continue;  // a malformed line
    if (!next.value()) break;
    scans.push_back(std::move(*next.value()));
  }
  if (!reader.source_status().ok()) Raise(reader.source_status().error());
  return scans;
}

// Runs `amloc localize` and returns its summary as a dict.
py::object Localize(const std::string& map, const std::string& log, const std::string& sensor,
                    double xy_res, int angles, const std::string& backend, int threads,
                    const std::string& representation, int max_steps, const std::string& poses,
                    const std::string& summary, const std::string& belief_out,
                    const std::string& figures, const std::string& figure_format) {
  LocalizeOptions options;
  const bool from_log = sensor == "auto";
  options.world = WorldOptionsOf(map, from_log ? "laser" : sensor, xy_res, angles, backend, threads,
                                 representation);
  if (from_log) options.world.sensor = ValueOrRaise(FirstScanKind(log, LogFormat::kAuto));
  options.input.log_path = log;
  options.input.max_steps = max_steps;
  options.outputs.poses_csv = poses;
  options.outputs.summary_json = summary;
  options.outputs.belief_out = belief_out;
  options.outputs.png_dir = figures;
  options.outputs.figure_format =
      ValueOrRaise(ParseName(figure_format, kFigureFormatNames, "figure_format"));
  Result<LocalizeSummary> result = [&] {
    py::gil_scoped_release unlocked;
    return RunLocalize(options, {});
  }();
  const LocalizeSummary s = ValueOrRaise(std::move(result));
  return py::module_::import("json").attr("loads")(s.ToJson().dump());
}

}  // namespace
}  // namespace amloc::python

PYBIND11_MODULE(amloc, m) {
  using namespace amloc;
  using namespace amloc::python;
  m.doc() = "Active Markov localization on a dense (x, y, theta) grid (amloc's engine)";

  py::class_<ScanEvent>(m, "Scan", "One range scan of a log, with the odometry pose at it")
      .def_readonly("timestamp", &ScanEvent::timestamp, "seconds, as the log gives it")
      .def_property_readonly(
          "odom", [](const ScanEvent& s) { return TupleOf(s.odom); },
          "odometry pose (x_m, y_m, theta_rad) of the frame the filter tracks")
      .def_property_readonly(
          "ranges", [](const ScanEvent& s) { return py::array(py::cast(s.ranges)); },
          "every beam's range as read (m)")
      .def_property_readonly(
          "truth",
          [](const ScanEvent& s) -> py::object {
            return s.truth ? py::cast(TupleOf(*s.truth)) : py::none();
          },
          "the reference pose in the world, where the log has one");

  m.def("read_log", &ReadLog, py::arg("path"), py::arg("sensor") = "laser",
        py::arg("format") = "auto",
        "Returns the scans of one sensor in a CARMEN or Wean log (malformed lines skipped)");

  py::class_<PyWorld, std::shared_ptr<PyWorld>>(m, "World",
                                                "A map, the grid over it and a sensor model")
      .def(py::init([](const std::string& map, const std::string& sensor, double xy_res, int angles,
                       const std::string& log, const std::string& backend, int threads) {
             return std::make_shared<PyWorld>(
                 WorldOptionsOf(map, sensor, xy_res, angles, backend, threads, "dense"), log);
           }),
           py::arg("map"), py::arg("sensor") = "laser", py::arg("xy_res") = 0.1,
           py::arg("angles") = 72, py::arg("log") = "", py::arg("backend") = "cpu",
           py::arg("threads") = 0)
      .def_property_readonly("shape",
                             [](const PyWorld& w) {
                               const GridGeometry& g = w.geometry();
                               return py::make_tuple(g.ntheta(), g.ny(), g.nx());
                             })
      .def_property_readonly("xy_res_m", [](const PyWorld& w) { return w.geometry().xy_res(); })
      .def_property_readonly(
          "map_to_world",
          [](const PyWorld& w) { return TupleOf(w.world().grid_map->map_to_world); },
          "the grid frame in the map's world frame (x_m, y_m, yaw_rad)")
      .def(
          "axes",
          [](const PyWorld& w, const std::string& frame) {
            const GridGeometry& g = w.geometry();
            const Pose2& m2w = w.world().grid_map->map_to_world;
            if (frame != "grid" && frame != "world")
              Raise(MakeError("", 0, "frame", "expected grid or world"));
            if (frame == "world" && m2w.theta != 0)
              Raise(
                  MakeError("", 0, "frame",
                            "the grid is rotated in the world; use frame='grid' and map_to_world"));
            const double dx = frame == "world" ? m2w.x : 0, dy = frame == "world" ? m2w.y : 0;
            std::vector<double> theta(g.ntheta()), y(g.ny()), x(g.nx());
            for (int i = 0; i < g.ntheta(); ++i) theta[i] = g.BinTheta(i);
            for (int i = 0; i < g.ny(); ++i) y[i] = g.CellCenterY(i) + dy;
            for (int i = 0; i < g.nx(); ++i) x[i] = g.CellCenterX(i) + dx;
            return py::make_tuple(py::array(py::cast(theta)), py::array(py::cast(y)),
                                  py::array(py::cast(x)));
          },
          py::arg("frame") = "world",
          "Returns (theta_rad, y_m, x_m): the belief array's axes at cell centres")
      .def_property_readonly(
          "free",
          [](const PyWorld& w) {
            const GridMap& gm = *w.world().grid_map;
            py::array_t<bool> free({gm.geometry.ny(), gm.geometry.nx()});
            auto out = free.mutable_unchecked<2>();
            for (int iy = 0; iy < gm.geometry.ny(); ++iy)
              for (int ix = 0; ix < gm.geometry.nx(); ++ix) out(iy, ix) = gm.IsFree(ix, iy);
            return free;
          },
          "(ny, nx) booleans: the cells the belief may hold")
      .def_property_readonly("sensors",
                             [](const PyWorld& w) { return w.world().model->rig.beams.size(); })
      .def("readings", &PyWorld::Readings, py::arg("scan"),
           "Returns the scan's ranges in the order of the rig's sensors")
      .def("grid_to_world",
           [](const PyWorld& w, const PoseTuple& p) {
             return TupleOf(w.world().grid_map->GridToWorld(PoseOf(p)));
           })
      .def(
          "filter", [](std::shared_ptr<PyWorld> w) { return PyFilter(w); },
          "Returns a dense filter in this world, uniform over the free cells");

  py::class_<BeliefEdit>(m, "BeliefEdit", "The context of Filter.edit_belief()")
      .def("__enter__", &BeliefEdit::Enter)
      .def("__exit__", [](BeliefEdit& edit, const py::args&) { edit.Exit(); });

  py::class_<PyFilter>(m, "Filter", "The dense Markov filter, stepped by hand")
      .def(
          "predict",
          [](PyFilter& f, const PoseTuple& from, const PoseTuple& to) {
            f.Predict(PoseOf(from), PoseOf(to));
          },
          py::arg("odom_from"), py::arg("odom_to"),
          "The motion update for odometry from one pose (x_m, y_m, theta_rad) to the next")
      .def(
          "correct",
          [](PyFilter& f, const std::vector<double>& ranges) {
            return CountsDict(f.Correct(ranges));
          },
          py::arg("ranges"), "The sensor update by every sensor's reading (rig order)")
      .def(
          "correct_beam",
          [](PyFilter& f, int k, double range) { return CountsDict(f.CorrectBeam(k, range)); },
          py::arg("k"), py::arg("range"))
      .def(
          "entropy", [](PyFilter& f) { return f.filter().Entropy(); }, "H(Bel) in nats")
      .def(
          "estimate",
          [](PyFilter& f) {
            const PoseEstimate e = f.filter().Estimate();
            py::dict d;
            d["pose_grid"] = TupleOf(e.pose);
            d["pose_world"] = TupleOf(f.world()->world().grid_map->GridToWorld(e.pose));
            d["mode_mass"] = e.mode_mass;
            return d;
          },
          "The estimate of the tracked frame: grid and world pose, mass of its mode")
      .def_property_readonly(
          "belief",
          [](py::object self) {
            return BeliefView(self.cast<PyFilter&>().filter().belief(), self, false);
          },
          "A read-only view (ntheta, ny, nx) of the belief, no copy; take it anew after an update")
      .def(
          "edit_belief", [](py::object self) { return BeliefEdit(self); },
          "`with f.edit_belief() as b:` writes the belief in place, no copy; leaving the block "
          "normalises it (a value that is not a probability resets it to uniform and raises)")
      .def(
          "set_belief",
          [](PyFilter& f, py::array_t<float, py::array::c_style | py::array::forcecast> values) {
            f.SetBelief(values.data(), static_cast<std::size_t>(values.size()));
          },
          py::arg("values"), "Replaces the belief by an (ntheta, ny, nx) array, normalised")
      .def(
          "expected_entropy",
          [](PyFilter& f, const std::string& method, const std::vector<int>& sensors,
             bool fallback) {
            const EntropyMethod m = ValueOrRaise(ParseName(method, kEntropyMethodNames, "method"));
            return py::array(py::cast(f.ExpectedEntropy(m, sensors, fallback)));
          },
          py::arg("method") = "exact", py::arg("sensors") = std::vector<int>(),
          py::arg("fallback") = true,
          "E_k[H] of reading each sensor once (all by default), in nats; gaussian gives "
          "exact's values where its check distrusts the mixture, unless fallback=False");

  m.def("localize", &Localize, py::arg("map"), py::arg("log"), py::arg("sensor") = "auto",
        py::arg("xy_res") = 0.1, py::arg("angles") = 360, py::arg("backend") = "auto",
        py::arg("threads") = 0, py::arg("representation") = "auto", py::arg("max_steps") = 0,
        py::arg("poses") = "", py::arg("summary") = "", py::arg("belief_out") = "",
        py::arg("figures") = "", py::arg("figure_format") = "png",
        "Runs `amloc localize` over a log and returns its summary (the --summary JSON) as a dict");
}
