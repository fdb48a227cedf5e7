// The Python module `landsite`: pybind11 bindings over the public headers (include/landsite/),
// one translation unit. Names map one to one onto the C++ API: types PascalCase, functions and
// fields snake_case; enum members are the names of FORMATS.md (`Status.no_solution`,
// `Method.sweep`), the same strings as the result records.
//
// Errors: the library never throws; its `Error` values become Python exceptions here, at the
// boundary. Input errors raise `landsite.Error`, a ValueError carrying `code`, `item`
// (`hazards[3]`) and `detail`; a file that cannot be read raises OSError.
//
// Threads: `Planner.solve` releases the GIL. A Planner is not thread-safe (solve.hpp), so each
// Python-side Planner holds a mutex taken while the GIL is released; the target and settings are
// copied first, with the GIL held, so that no other Python thread can change them mid-solve
// (solve.hpp: settings are read, never written, during a solve).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/frontend.hpp"
#include "landsite/generate.hpp"
#include "landsite/geometry.hpp"
#include "landsite/io.hpp"
#include "landsite/raster.hpp"
#include "landsite/render.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"

namespace py = pybind11;
using namespace pybind11::literals;  // NOLINT(google-build-using-namespace): "x"_a

namespace landsite {
namespace {

// ---- errors ------------------------------------------------------------------------------

// Raises the Python form of a library error: OSError for a file that could not be read or
// written (what Python's own file functions raise), else landsite.Error (a ValueError) with the
// fields of the C++ Error as attributes. `prefix` names the file, as the command line does
// (docs/design.md "Adding an input format": the message names the file, the item and
// the reason).
[[noreturn]] void raise_error(const Error& error, const std::string& prefix = {}) {
  const std::string message = prefix.empty() ? error.message() : prefix + ": " + error.message();
  if (error.code == ErrorCode::kIo) {
    PyErr_SetString(PyExc_OSError, message.c_str());
    throw py::error_already_set();
  }
  // The exception type is looked up in the module rather than kept in a static: the module keeps
  // no state of its own, and this path runs only on bad input.
  const py::object type = py::module_::import("landsite").attr("Error");
  py::object exc = type(message);
  exc.attr("code") = error.code;
  exc.attr("item") = error.item;
  exc.attr("detail") = error.detail;
  PyErr_SetObject(type.ptr(), exc.ptr());
  throw py::error_already_set();
}

template <class T>
T value_or_raise(Expected<T>&& expected, const std::string& prefix = {}) {
  if (!expected) raise_error(expected.error(), prefix);
  return std::move(expected).value();
}

// Each scenario warning (unknown keys, ...) becomes a Python UserWarning; a warnings filter
// that turns warnings into errors makes the load raise, as Python code expects.
void warn_all(const std::vector<std::string>& warnings, const std::string& prefix) {
  for (const std::string& w : warnings) {
    const std::string text = prefix.empty() ? w : prefix + ": " + w;
    if (PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 1) != 0) throw py::error_already_set();
  }
}

// ---- small helpers -----------------------------------------------------------------------

// repr() of a double: Python's own shortest round-trip form.
std::string fmt_double(double v) { return py::repr(py::float_(v)).cast<std::string>(); }

std::string repr_vec2(Vec2 v) { return "Vec2(" + fmt_double(v.x) + ", " + fmt_double(v.y) + ")"; }

std::string repr_pose2(const Pose2& p) {
  return "Pose2(" + repr_vec2(p.t) + ", " + fmt_double(p.theta) + ")";
}

// A Vec2 from any sequence of two numbers, so that (x, y) tuples and [x, y] lists are accepted
// wherever a Vec2 is (through py::implicitly_convertible below).
Vec2 vec2_from_sequence(const py::sequence& s) {
  if (py::isinstance<py::str>(s) || py::isinstance<py::bytes>(s)) {
    throw py::type_error("Vec2: expected two numbers (x, y), got a string");
  }
  if (s.size() != 2) {
    throw py::value_error("Vec2: expected two numbers (x, y), got a sequence of " +
                          std::to_string(s.size()));
  }
  try {
    return {s[0].cast<double>(), s[1].cast<double>()};
  } catch (const py::cast_error&) {
    throw py::type_error("Vec2: expected two numbers (x, y)");
  }
}

// A Vec2 from a numpy array of two numbers (shape (2,)); any numeric dtype is converted.
Vec2 vec2_from_array(const py::array& a) {
  if (a.ndim() != 1 || a.shape(0) != 2) {
    throw py::value_error("Vec2: expected an array of shape (2,), got shape " +
                          std::string(py::str(a.attr("shape"))));
  }
  const auto values = py::array_t<double, py::array::forcecast>::ensure(a);
  if (!values) throw py::type_error("Vec2: expected an array of two numbers");
  return {values.at(0), values.at(1)};
}

// Keyword construction of a plain settings-like struct: `SolveSettings(method=..., headings=90)`.
// Each keyword is set as an attribute of a default-constructed copy, so it goes through the same
// typed property (and its conversion errors) as `s.headings = 90`; unknown names are a
// TypeError, as for a Python function.
template <class T>
void def_keyword_init(py::class_<T>& cls, const char* doc) {
  cls.def(py::init([](const py::kwargs& kwargs) {
            py::object self = py::cast(T{});
            for (const auto& [key, value] : kwargs) {
              if (!py::hasattr(self, key)) {
                throw py::type_error(std::string(py::str(py::type::of(self).attr("__name__"))) +
                                     ": unknown field '" + std::string(py::str(key)) + "'");
              }
              py::setattr(self, key, value);
            }
            return self.cast<T>();
          }),
          doc);
}

// A read-only property that returns a copy, so that `result.pose.theta = 0` cannot change a
// result behind its back.
template <class C, class D>
void def_copy(py::class_<C>& cls, const char* name, D C::*member, const char* doc) {
  cls.def_property_readonly(
      name, [member](const C& self) { return self.*member; }, doc);
}

// A read-write property that copies in and out. For list and optional fields this is what keeps
// Python safe: pybind11's default would hand out references into the vector (or optional), which
// dangle once the field is assigned again. So `s.hazards.append(h)` changes nothing; assign a
// whole list instead.
template <class C, class D>
void def_value(py::class_<C>& cls, const char* name, D C::*member, const char* doc) {
  cls.def_property(
      name, [member](const C& self) { return self.*member; },
      [member](C& self, D value) { self.*member = std::move(value); }, doc);
}

// The Python side of a Planner: the planner and the lock that serialises solves on it. The
// extra planners of solve_many(threads=K) are made on first use and kept (they are set up once,
// like the first), guarded by the same lock.
struct PyPlanner {
  explicit PyPlanner(Scenario s) : scenario(std::move(s)) { planners.at(0); }
  Scenario scenario;
  PlannerSet planners{scenario, 1};  // worker 0 is the Python Planner's own, built at once
  std::mutex mutex;
};

// The (N, 2) targets of solve_many, copied out of any array-like (a numpy array of any numeric
// dtype, a list of pairs) with the GIL held.
std::vector<Vec2> targets_from_array(const py::object& targets) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(targets);
  if (!a) throw py::type_error("solve_many: targets must be an (N, 2) array of numbers");
  if (a.ndim() != 2 || a.shape(1) != 2) {
    throw py::value_error("solve_many: targets must have shape (N, 2), got shape " +
                          std::string(py::str(a.attr("shape"))));
  }
  std::vector<Vec2> out(static_cast<std::size_t>(a.shape(0)));
  const auto view = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    out[static_cast<std::size_t>(i)] = {view(i, 0), view(i, 1)};
    if (!std::isfinite(view(i, 0)) || !std::isfinite(view(i, 1))) {
      throw py::value_error("solve_many: targets[" + std::to_string(i) + "] is not finite");
    }
  }
  return out;
}

// One row of solve_many's columns: the record's numbers (FORMATS.md "Result record").
struct SolvedRow {
  std::uint8_t status = 0;
  double x = std::numeric_limits<double>::quiet_NaN();
  double y = std::numeric_limits<double>::quiet_NaN();
  double theta = std::numeric_limits<double>::quiet_NaN();
  double offset = kInf;
  double bound = std::numeric_limits<double>::quiet_NaN();
  double clearance = kInf;
};

SolvedRow row_of(const SolveResult& r) {
  SolvedRow row;
  row.status = static_cast<std::uint8_t>(r.status);
  if (r.pose) {
    row.x = r.pose->t.x;
    row.y = r.pose->t.y;
    row.theta = r.pose->theta;
  }
  row.offset = r.offset;
  row.bound = r.bound;
  row.clearance = r.clearance;
  return row;
}

// Solves every target on `threads` planners (the Python Planner's own and threads - 1 kept
// copies of its scenario), each taking the next unsolved target (landsite/frontend.hpp). Runs
// without the GIL; the caller holds p.mutex.
std::vector<SolvedRow> solve_all(PyPlanner& p, const std::vector<Vec2>& targets,
                                 const SolveSettings& settings, int threads) {
  // No more planners than targets; at least the Python Planner's own.
  const auto count = static_cast<std::size_t>(threads);
  p.planners.grow(std::min(count, targets.size()));
  std::vector<SolvedRow> rows;
  rows.reserve(targets.size());
  for (const SolveResult& r : solve_targets(p.planners, targets, settings, count)) {
    rows.push_back(row_of(r));
  }
  return rows;
}

// The columns of solve_many as numpy arrays, in a SolveManyResult named tuple.
py::object columns_of(const std::vector<SolvedRow>& rows) {
  const auto n = static_cast<py::ssize_t>(rows.size());
  py::array_t<std::uint8_t> status(n);
  std::array<py::array_t<double>, 6> values{py::array_t<double>(n), py::array_t<double>(n),
                                            py::array_t<double>(n), py::array_t<double>(n),
                                            py::array_t<double>(n), py::array_t<double>(n)};
  auto s = status.mutable_unchecked<1>();
  std::array<double*, 6> out{};
  for (std::size_t c = 0; c < values.size(); ++c) out[c] = values[c].mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) {
    const SolvedRow& r = rows[static_cast<std::size_t>(i)];
    s(i) = r.status;
    out[0][i] = r.x;
    out[1][i] = r.y;
    out[2][i] = r.theta;
    out[3][i] = r.offset;
    out[4][i] = r.bound;
    out[5][i] = r.clearance;
  }
  const py::object tuple_type = py::module_::import("landsite").attr("SolveManyResult");
  return tuple_type(status, values[0], values[1], values[2], values[3], values[4], values[5]);
}

}  // namespace
}  // namespace landsite

PYBIND11_MODULE(landsite, m) {
  using namespace landsite;  // NOLINT(google-build-using-namespace): the module binds all of it

  m.doc() =
      "landsite: where a spacecraft touches down on a hazardous small body (Nelson & Schaub, "
      "'Landing Site Selection Using a Geometrically Conforming Footprint on Hazardous Small "
      "Bodies'). Bindings of the C++ library: load a scenario, set up a Planner once, solve "
      "targets; every returned pose has passed verify() with the true rotation.";
  m.attr("__version__") = LANDSITE_VERSION;

  // ---- errors ----------------------------------------------------------------------------
  py::enum_<ErrorCode>(m, "ErrorCode", "Why a call could not run (expected.hpp).")
      .value("io", ErrorCode::kIo, "a file could not be opened, read or written")
      .value("parse", ErrorCode::kParse, "the text is not well-formed (JSON, CSV, a number)")
      .value("invalid", ErrorCode::kInvalid, "well-formed but violates the contract")
      .value("usage", ErrorCode::kUsage, "the caller asked for something that makes no sense");
  m.add_object("Error", py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
                            "landsite.Error",
                            "An input error (a ValueError): `code` (ErrorCode), `item` (the "
                            "offending element, e.g. 'hazards[3]', or ''), `detail` (why). "
                            "str() is 'item: detail', prefixed by the file name when loading.",
                            PyExc_ValueError, nullptr)));

  // ---- geometry --------------------------------------------------------------------------
  py::class_<Vec2> vec2(m, "Vec2",
                        "A point or vector of the plane. Wherever a Vec2 is expected, a tuple or "
                        "list of two numbers is accepted.");
  vec2.def(py::init<>())
      .def(py::init([](double x, double y) {
             return Vec2{x, y};
           }),
           "x"_a, "y"_a)
      .def(py::init(&vec2_from_array), "xy"_a, "From a numpy array of shape (2,).")
      .def(py::init(&vec2_from_sequence), "xy"_a, "From a sequence of two numbers.")
      .def_readwrite("x", &Vec2::x)
      .def_readwrite("y", &Vec2::y)
      .def("__add__", [](Vec2 a, Vec2 b) { return a + b; })
      .def("__sub__", [](Vec2 a, Vec2 b) { return a - b; })
      .def("__neg__", [](Vec2 a) { return -a; })
      .def("__mul__", [](Vec2 a, double s) { return a * s; })
      .def("__rmul__", [](Vec2 a, double s) { return a * s; })
      .def("__truediv__", [](Vec2 a, double s) { return a / s; })
      .def("__eq__", [](Vec2 a, Vec2 b) { return a == b; })
      .def("__len__", [](Vec2) { return 2; })
      .def("__iter__", [](Vec2 a) { return py::iter(py::make_tuple(a.x, a.y)); })
      .def("__repr__", &repr_vec2);
  py::implicitly_convertible<py::tuple, Vec2>();
  py::implicitly_convertible<py::list, Vec2>();
  py::implicitly_convertible<py::array, Vec2>();

  py::class_<Box2>(m, "Box2", "Axis-aligned box; empty when min > max in either axis.")
      .def(py::init<>(), "The empty box.")
      .def(py::init([](Vec2 lo, Vec2 hi) {
             return Box2{lo, hi};
           }),
           "min"_a, "max"_a)
      .def_readwrite("min", &Box2::min)
      .def_readwrite("max", &Box2::max)
      .def("expand", &Box2::expand, "p"_a, "Grows the box to contain p.")
      .def("contains", &Box2::contains, "p"_a, "tol"_a = 0.0, "p inside or within tol.")
      .def("intersects", &Box2::intersects, "other"_a)
      .def("size", &Box2::size, "max - min.")
      .def("inflated", &Box2::inflated, "r"_a, "The box grown by r on every side.")
      .def("__repr__", [](const Box2& b) {
        return "Box2(" + repr_vec2(b.min) + ", " + repr_vec2(b.max) + ")";
      });

  py::class_<Pose2>(m, "Pose2",
                    "Rigid motion of the plane: p_surface = R(theta) p_lander + t; theta in "
                    "radians, counter-clockwise (FORMATS.md 'Conventions').")
      .def(py::init([](Vec2 t, double theta) {
             return Pose2{t, theta};
           }),
           "t"_a = Vec2{}, "theta"_a = 0.0)
      .def_readwrite("t", &Pose2::t, "translation: where the lander origin F lands")
      .def_readwrite("theta", &Pose2::theta, "radians, counter-clockwise")
      .def("apply", &Pose2::apply, "p"_a, "R(theta) p + t.")
      .def("inverse", &Pose2::inverse, "The inverse motion.")
      .def("compose", &Pose2::compose, "other"_a, "(self * other)(p) = self(other(p)).")
      .def("__repr__", &repr_pose2);

  py::class_<ConvexPolygon>(m, "ConvexPolygon",
                            "Counter-clockwise strictly convex polygon with outward unit edge "
                            "normals. Only from_points makes one, so every instance is valid.")
      .def_static(
          "from_points",
          [](const std::vector<Vec2>& points) {
            return value_or_raise(ConvexPolygon::from_points(points));
          },
          "points"_a,
          "Validates and normalises a vertex list (either orientation; closing and consecutive "
          "duplicate vertices and collinear vertices dropped). Raises landsite.Error with the "
          "reason on fewer than 3 distinct vertices, a non-finite coordinate, zero area, a "
          "self-intersection or a reflex vertex.")
      .def(
          "vertices",
          [](const ConvexPolygon& p) {
            return std::vector<Vec2>(p.vertices().begin(), p.vertices().end());
          },
          "The vertices, counter-clockwise.")
      .def(
          "normals",
          [](const ConvexPolygon& p) {
            return std::vector<Vec2>(p.normals().begin(), p.normals().end());
          },
          "Outward unit normals; normal i belongs to edge i -> i+1.")
      .def("size", &ConvexPolygon::size, "Number of vertices.")
      .def("__len__", &ConvexPolygon::size)
      .def("bbox", &ConvexPolygon::bbox, "Bounding box.")
      .def("area", &ConvexPolygon::area, "Area (> 0).")
      .def("vertex_centroid", &ConvexPolygon::vertex_centroid,
           "The vertex average (paper Alg. 1 lines 2-5), not the area centroid.")
      .def("radius_about", &ConvexPolygon::radius_about, "center"_a,
           "Largest distance from center to a vertex.")
      .def("support", &ConvexPolygon::support, "dir"_a, "max over vertices of dot(dir, v).")
      .def("transformed", &ConvexPolygon::transformed, "pose"_a, "The polygon moved by pose.")
      .def("__repr__", [](const ConvexPolygon& p) {
        std::string s = "ConvexPolygon.from_points([";
        for (std::size_t i = 0; i < p.size(); ++i) {
          s += (i ? ", (" : "(") + fmt_double(p.vertices()[i].x) + ", " +
               fmt_double(p.vertices()[i].y) + ")";
        }
        return s + "])";
      });

  // ---- scenario --------------------------------------------------------------------------
  py::class_<Scenario> scenario(
      m, "Scenario",
      "A landing problem (FORMATS.md 'Scenario file'): hazards in the surface frame S, lander "
      "pieces in the lander frame F, the region F must stay in, the optional target L. List "
      "fields are copied in and out: assign a whole list (s.hazards = [...]), appending to the "
      "returned list changes nothing.");
  def_keyword_init(scenario,
                   "Scenario(name=..., region=..., lander=..., hazards=..., target=..., "
                   "weights=...): any field by keyword; the rest default (an empty region, "
                   "which validate() rejects until it is set).");
  def_value(scenario, "lander", &Scenario::lander, "list of ConvexPolygon, lander frame F");
  def_value(scenario, "hazards", &Scenario::hazards, "list of ConvexPolygon, surface frame S");
  def_value(scenario, "target", &Scenario::target, "L (Vec2) or None");
  scenario.def_readwrite("name", &Scenario::name, "free text")
      .def_readwrite("region", &Scenario::region, "bounds on F, surface frame S")
      .def_readwrite("weights", &Scenario::weights, "diagonal of Q for x and y (paper Eq. 1)")
      .def("d_sr", &Scenario::d_sr, "D_sr: the region's longest side.")
      .def("lander_radius", &Scenario::lander_radius,
           "Largest distance from F to any lander vertex: the enclosing circle about F.")
      .def("tolerance", &Scenario::tolerance, "1e-9 D_sr: lengths below it are not told apart.")
      .def("__repr__", [](const Scenario& s) {
        return "<Scenario '" + s.name + "': " + std::to_string(s.hazards.size()) + " hazards, " +
               std::to_string(s.lander.size()) + " lander pieces>";
      });

  m.def(
      "validate",
      [](const Scenario& s) {
        if (const auto valid = validate(s); !valid) raise_error(valid.error());
      },
      "scenario"_a,
      "Checks a scenario assembled in code (region min < max, weights > 0, a lander); raises "
      "landsite.Error naming the first violation.");
  m.def("weighted_offset", &weighted_offset, "weights"_a, "f"_a, "l"_a,
        "sqrt(qx (f.x - l.x)^2 + qy (f.y - l.y)^2) (FORMATS.md 'offset').");

  m.def(
      "parse_scenario",
      [](const std::string& text) {
        LoadedScenario loaded = value_or_raise(parse_scenario(text));
        warn_all(loaded.warnings, {});
        return std::move(loaded.scenario);
      },
      "text"_a,
      "Parses scenario JSON text. Raises landsite.Error naming the item ('hazards[3]') and the "
      "reason; each warning (unknown keys) is issued as a UserWarning.");
  m.def(
      "load_scenario",
      [](const std::filesystem::path& path) {
        LoadedScenario loaded = value_or_raise(read_scenario(path), path.string());
        warn_all(loaded.warnings, path.string());
        return std::move(loaded.scenario);
      },
      "path"_a,
      "Reads and parses a scenario file. Raises OSError when it cannot be read, landsite.Error "
      "'PATH: item: reason' when its content is invalid.");
  m.def(
      "parse_targets", [](const std::string& text) { return value_or_raise(parse_targets(text)); },
      "text"_a,
      "Parses targets CSV (one 'x,y' per line; blank and '#' lines skipped) into a list of Vec2. "
      "Raises landsite.Error naming the line.");
  m.def(
      "load_targets",
      [](const std::filesystem::path& path) {
        return value_or_raise(load_targets(path), path.string());
      },
      "path"_a, "Reads a targets CSV file; errors as load_scenario.");

  // ---- solving ---------------------------------------------------------------------------
  py::enum_<Status> status(m, "Status",
                           "How a solve ended (FORMATS.md 'status'); .name is the record's "
                           "string. Infeasible is an answer, not an error.");
  for (Status v : kStatuses) status.value(std::string(to_string(v)).c_str(), v);
  py::enum_<Method> method(m, "Method",
                           "The solution methods; .name is the record's and the command line's "
                           "string ('sweep', ...). Members are the methods this build knows.");
  for (const MethodInfo& info : kMethods) method.value(std::string(info.name).c_str(), info.id);
  m.def(
      "parse_method", [](const std::string& name) { return parse_method(name); }, "name"_a,
      "The Method named name ('sweep', 'exact', ...), or None.");
  m.def(
      "to_string", [](Status s) { return std::string(to_string(s)); }, "status"_a);
  m.def(
      "to_string", [](Method v) { return std::string(to_string(v)); }, "method"_a);

  py::class_<MiqpSettings> miqp(m, "MiqpSettings",
                                "Settings of the paper's MIQP (Sec. III-IV); defaults are the "
                                "paper's.");
  def_keyword_init(miqp, "MiqpSettings(**fields): any field by keyword, the rest default.");
  miqp.def_readwrite("reference_angles", &MiqpSettings::reference_angles,
                     "theta_R/S = 0, 360/N, ... degrees (paper: 18 x 20 deg)")
      .def_readwrite("reference_angle_deg", &MiqpSettings::reference_angle_deg,
                     "solve this one reference angle only (degrees), or None")
      .def_readwrite("iteration_factor", &MiqpSettings::iteration_factor,
                     "Lambda = iteration_factor x tree depth")
      .def_readwrite("zeta", &MiqpSettings::zeta,
                     "Alg. 3 line 11: Lambda <- zeta Lambda per incumbent")
      .def_readwrite("tau", &MiqpSettings::tau, "feasibility tolerance of the relaxed binaries")
      .def_readwrite("big_m", &MiqpSettings::big_m, "D_i; None means D_sr")
      .def_readwrite("upper_bound", &MiqpSettings::upper_bound,
                     "D_sr of Eq. 10c; None means the region's longest side")
      .def_readwrite("attitude_half_range_rad", &MiqpSettings::attitude_half_range_rad,
                     "Eq. 10b bound; None means half the reference step")
      .def_readwrite("complete_axes", &MiqpSettings::complete_axes,
                     "add the lander's normals (beyond the paper)")
      .def_readwrite("prune", &MiqpSettings::prune, "drop hazard pairs that cannot touch near L")
      .def_readwrite("vertex_form", &MiqpSettings::vertex_form,
                     "one row per lander vertex (docs/miqp.md)");

  py::class_<SolveSettings> settings(m, "SolveSettings",
                                     "Settings of a solve; read, never written, during it.");
  def_keyword_init(settings,
                   "SolveSettings(**fields): any field by keyword (method=Method.sweep, "
                   "headings=360, ...), the rest default.");
  settings.def_readwrite("method", &SolveSettings::method)
      .def_readwrite("headings", &SolveSettings::headings,
                     "sweep: headings 0, 2 pi / N, ...; None means 360")
      .def_readwrite("time_limit_s", &SolveSettings::time_limit_s,
                     "wall-clock limit per target, seconds; None means the default limit "
                     "(DEFAULT_TIME_LIMIT_S)")
      .def_readwrite("tolerance", &SolveSettings::tolerance,
                     "exact: optimality tolerance, a fraction of D_sr; None means 1e-6")
      .def_readwrite("margin", &SolveSettings::margin,
                     "hazards grown by this distance (scenario units)")
      .def_readwrite("footprint_radius", &SolveSettings::footprint_radius,
                     "circle: radius; None means the lander's enclosing radius")
      .def_readwrite("alternatives", &SolveSettings::alternatives, "extra ranked poses to report")
      .def_readwrite("separation", &SolveSettings::separation,
                     "minimum distance between ranked poses; None means the lander's "
                     "enclosing diameter")
      .def_property(
          "miqp", [](SolveSettings& s) -> MiqpSettings& { return s.miqp_settings(); },
          [](SolveSettings& s, std::optional<MiqpSettings> given) { s.miqp = std::move(given); },
          py::return_value_policy::reference_internal,
          "fine/coarse: MiqpSettings, changed in place (reading it gives the paper's settings "
          "and counts as setting them); assign None to unset");
  m.attr("DEFAULT_TIME_LIMIT_S") = kDefaultTimeLimitS;
  m.def(
      "check_settings",
      [](const SolveSettings& s) {
        if (auto checked = check_settings(s); !checked) raise_error(checked.error());
      },
      "settings"_a,
      "Raises landsite.Error (code usage) when settings sets an option that settings.method "
      "does not use; Planner.solve() checks the same.");
  m.def(
      "apply_option",
      [](SolveSettings& s, const std::string& key, const std::string& text) {
        if (auto applied = apply_option(s, key, text); !applied) raise_error(applied.error());
      },
      "settings"_a, "key"_a, "text"_a,
      "Sets the solve option named key (the command-line name without dashes: 'margin', "
      "'dispersion', ...) from its command-line text ('0.2', '0.1,0.05,30'), as `landsite solve` "
      "and the server do. Raises landsite.Error (code usage) on an unknown key or a bad value.");

  py::class_<Alternative> alternative(m, "Alternative", "One more ranked safe pose.");
  def_copy(alternative, "pose", &Alternative::pose, "Pose2");
  alternative.def_readonly("offset", &Alternative::offset)
      .def_readonly("clearance", &Alternative::clearance)
      .def("__repr__", [](const Alternative& a) {
        return "Alternative(" + repr_pose2(a.pose) + ", offset=" + fmt_double(a.offset) + ")";
      });

  py::class_<SolveResult> result(m, "SolveResult",
                                 "The same for every method (FORMATS.md 'Result record'). "
                                 "Read-only; result_to_json() gives the record.");
  result.def_readonly("method", &SolveResult::method).def_readonly("status", &SolveResult::status);
  def_copy(result, "target", &SolveResult::target, "L used for this solve (Vec2)");
  def_copy(result, "pose", &SolveResult::pose, "a verified safe Pose2, or None");
  def_copy(result, "alternatives", &SolveResult::alternatives, "list of Alternative");
  result.def_readonly("offset", &SolveResult::offset, "weighted distance F - L; inf without a pose")
      .def_readonly("offset_pct", &SolveResult::offset_pct, "100 offset / D_sr")
      .def_readonly("bound", &SolveResult::bound, "proven lower bound on the offset; nan if none")
      .def_readonly("clearance", &SolveResult::clearance,
                    "from verify, never negative for a returned pose")
      .def_readonly("time_ms", &SolveResult::time_ms, "wall time of the solve")
      .def_property_readonly(
          "counters",
          [](const SolveResult& r) {
            py::dict d;
            for (std::size_t i = 0; i < r.counter_count && i < r.counters.size(); ++i) {
              if (r.counters[i].name != nullptr) d[r.counters[i].name] = r.counters[i].value;
            }
            return d;
          },
          "method-specific counters, {name: value} (a new dict each time)")
      .def(
          "counter", [](const SolveResult& r, const std::string& name) { return r.counter(name); },
          "name"_a, "The counter's value, or None.")
      .def("__repr__", [](const SolveResult& r) {
        return "<SolveResult " + std::string(to_string(r.method)) + " " +
               std::string(to_string(r.status)) +
               (r.pose ? " " + repr_pose2(*r.pose) + " offset=" + fmt_double(r.offset)
                       : std::string(" no pose")) +
               ">";
      });

  py::class_<PyPlanner>(m, "Planner",
                        "Set up once per scenario (allocates and indexes), then solve many "
                        "targets. solve() releases the GIL; calls on one Planner from several "
                        "threads run one at a time, so use one Planner per thread to run in "
                        "parallel.")
      .def(py::init([](const Scenario& s) {
             if (const auto valid = validate(s); !valid) raise_error(valid.error());
             Scenario copy = s;  // with the GIL held: the Python object may change afterwards
             py::gil_scoped_release release;
             return std::make_unique<PyPlanner>(std::move(copy));
           }),
           "scenario"_a,
           "Copies and indexes the scenario; raises landsite.Error when validate() fails.")
      .def(
          "scenario", [](const PyPlanner& p) { return p.scenario; },
          "A copy of the planner's scenario.")
      .def(
          "solve",
          [](PyPlanner& p, Vec2 target, const SolveSettings& settings_in) {
            if (auto checked = check_settings(settings_in); !checked) raise_error(checked.error());
            const SolveSettings copy = settings_in;  // copied with the GIL held
            py::gil_scoped_release release;
            const std::lock_guard<std::mutex> lock(p.mutex);
            return solve_record(p.planners.at(0), target, copy);
          },
          "target"_a, "settings"_a = SolveSettings{},
          "The safe pose closest to target by settings.method. The pose (if any) has passed "
          "verify; clearance comes from it. Runs without the GIL. Raises landsite.Error when "
          "settings sets an option that the method does not use.")
      .def(
          "solve_many",
          [](PyPlanner& p, const py::object& targets, const SolveSettings& settings_in,
             int threads) {
            if (threads < 1) throw py::value_error("solve_many: threads must be at least 1");
            if (auto checked = check_settings(settings_in); !checked) raise_error(checked.error());
            if (settings_in.alternatives > 0) {
              throw py::value_error(
                  "solve_many: alternatives are not returned as columns; use solve() for them");
            }
            const std::vector<Vec2> points = targets_from_array(targets);
            const SolveSettings copy = settings_in;  // copied with the GIL held
            std::vector<SolvedRow> rows;
            {
              py::gil_scoped_release release;
              const std::lock_guard<std::mutex> lock(p.mutex);
              rows = solve_all(p, points, copy, threads);
            }
            return columns_of(rows);
          },
          "targets"_a, "settings"_a = SolveSettings{}, "threads"_a = 1,
          "Solves each row of targets (an (N, 2) array or a list of (x, y)) and returns a "
          "SolveManyResult of numpy arrays of length N: status (uint8, the Status values), x, y, "
          "theta (nan without a pose), offset (inf without a pose), bound (nan without one), "
          "clearance. Every pose has passed verify. Runs without the GIL, on `threads` planners "
          "(this one and threads - 1 copies of its scenario, kept for later calls).");

  m.attr("SolveManyResult") =
      py::module_::import("collections")
          .attr("namedtuple")("SolveManyResult", py::make_tuple("status", "x", "y", "theta",
                                                                "offset", "bound", "clearance"));
  m.attr("SolveManyResult").attr("__module__") = "landsite";
  m.attr("SolveManyResult").attr("__doc__") =
      "The columns of Planner.solve_many, numpy arrays of length N: status (uint8: "
      "landsite.Status(value)), x, y, theta, offset, bound, clearance.";

  // ---- verify ----------------------------------------------------------------------------
  py::class_<Overlap>(m, "Overlap", "One lander piece overlapping one hazard.")
      .def_readonly("lander_piece", &Overlap::lander_piece)
      .def_readonly("hazard", &Overlap::hazard)
      .def_readonly("depth", &Overlap::depth, "penetration depth, > 0")
      .def("__repr__", [](const Overlap& o) {
        return "Overlap(lander_piece=" + std::to_string(o.lander_piece) +
               ", hazard=" + std::to_string(o.hazard) + ", depth=" + fmt_double(o.depth) + ")";
      });

  py::class_<VerifyReport> report(m, "VerifyReport", "What verify found.");
  def_copy(report, "overlaps", &VerifyReport::overlaps, "every overlapping pair, list of Overlap");
  report
      .def_readonly("safe", &VerifyReport::safe,
                    "no piece overlaps any hazard by more than the tolerance")
      .def_readonly("in_region", &VerifyReport::in_region, "F lies in the region")
      .def_readonly("clearance", &VerifyReport::clearance,
                    "smallest signed distance piece-hazard (true rotation); inf without hazards")
      .def_readonly("nearest_piece", &VerifyReport::nearest_piece)
      .def_readonly("nearest_hazard", &VerifyReport::nearest_hazard)
      .def("__bool__", [](const VerifyReport& r) { return r.safe && r.in_region; })
      .def("__repr__", [](const VerifyReport& r) {
        return std::string("<VerifyReport safe=") + (r.safe ? "True" : "False") +
               " in_region=" + (r.in_region ? "True" : "False") +
               " clearance=" + fmt_double(r.clearance) + ">";
      });

  m.def(
      "verify",
      [](const Scenario& s, const Pose2& pose, double tol) { return verify(s, pose, tol); },
      "scenario"_a, "pose"_a, "tol"_a = -1.0,
      "The independent exact safety check with the true rotation: every lander piece placed at "
      "pose against every hazard (separating axes, exact signed distances). tol < 0 means "
      "scenario.tolerance(). The report is truthy when safe and in the region.");

  // ---- records and pictures --------------------------------------------------------------
  m.def("result_to_json", &result_to_json, "result"_a, "scenario"_a,
        "One result record as a single-line JSON object (FORMATS.md 'Result record'), the same "
        "text as `landsite solve --json`.");

  py::class_<DrawnPose> drawn(m, "DrawnPose", "A footprint to draw.");
  def_keyword_init(drawn, "DrawnPose(pose=..., label=..., show_circle=..., rgb=...).");
  drawn.def_readwrite("pose", &DrawnPose::pose)
      .def_readwrite("label", &DrawnPose::label, "legend text, may be empty")
      .def_readwrite("show_circle", &DrawnPose::show_circle, "the enclosing circle about F")
      .def_readwrite("rgb", &DrawnPose::rgb, "fill colour, 0xRRGGBB");

  py::class_<RenderOptions> render(m, "RenderOptions", "What render_to_file draws.");
  def_keyword_init(render, "RenderOptions(target=..., poses=[...], ...).");
  def_value(render, "target", &RenderOptions::target, "red X (Vec2), or None");
  def_value(render, "poses", &RenderOptions::poses, "list of DrawnPose, drawn in order");
  render
      .def_readwrite("circle_radius", &RenderOptions::circle_radius,
                     "0: the lander's enclosing radius")
      .def_readwrite("title", &RenderOptions::title, "default: the scenario's name")
      .def_readwrite("width_px", &RenderOptions::width_px,
                     "picture width; height follows the region's aspect");

  m.def(
      "render_to_file",
      [](const Scenario& s, const RenderOptions& options, const std::filesystem::path& path) {
        if (const auto error = render_to_file(s, options, path); !error) raise_error(error.error());
      },
      "scenario"_a, "options"_a, "path"_a,
      "Writes an SVG, PNG or PDF picture chosen by the extension, atomically. Raises OSError "
      "when the file cannot be written, landsite.Error for a bad request.");
  // ---- terrain (docs/terrain.md) ----------------------------------------------------------
  m.def(
      "terrain",
      [](const std::filesystem::path& input, const std::optional<std::filesystem::path>& output,
         double max_slope, double max_roughness, std::optional<double> window, bool mask,
         std::optional<double> threshold, std::optional<std::vector<ConvexPolygon>> lander,
         std::optional<Vec2> target, double margin, double simplify,
         const std::optional<std::filesystem::path>& hazard_raster, const std::string& name) {
        TerrainJob job;
        job.input = input;
        job.mask = mask;
        job.threshold = threshold;
        job.detection.max_slope_deg = max_slope;
        job.detection.max_roughness = max_roughness;
        if (window) job.detection.window = *window;
        if (window && !(*window > 0.0)) {
          raise_error(Error{ErrorCode::kUsage, "window", "is not a positive length"});
        }
        job.lander = lander ? *lander : paper_lander();
        job.target = target;
        job.margin = margin;
        job.simplify = simplify;
        job.name = name;
        auto vectorised = [&] {
          py::gil_scoped_release release;
          return run_terrain(job);
        }();
        if (!vectorised)
          raise_error(vectorised.error(), vectorised.error().code == ErrorCode::kUsage
                                              ? std::string()
                                              : input.string());
        const std::string text = scenario_to_json_text(vectorised->scenario);
        if (hazard_raster) {
          if (auto err = write_mask_geotiff(*hazard_raster, vectorised->decision); !err) {
            raise_error(err.error(), hazard_raster->string());
          }
        }
        if (output) {
          if (auto err = write_file_atomically(*output, text); !err)
            raise_error(err.error(), output->string());
        }
        const TerrainReport& r = vectorised->report;
        py::dict counts;
        counts["nodata"] = r.counts.nodata;
        counts["no_plane"] = r.counts.no_plane;
        counts["slope"] = r.counts.slope;
        counts["roughness"] = r.counts.roughness;
        py::dict seconds;
        seconds["read"] = r.times.read;
        seconds["detect"] = r.times.detect;
        seconds["vectorise"] = r.times.vectorise;
        seconds["simplify"] = r.times.simplify;
        seconds["decompose"] = r.times.decompose;
        py::dict d;
        d["scenario"] = text;
        d["cells"] = r.grid.cells();
        d["hazard_cells"] = r.hazard_cells;
        d["window"] = r.window;
        d["counts"] = counts;
        d["hazard_cell_area"] = r.hazard_cell_area;
        d["polygon_area"] = r.polygon_area;
        d["added_pct"] = r.added_pct;
        d["polygons"] = r.polygons;
        d["holes"] = r.holes;
        d["vertices"] = r.vertices;
        d["pieces"] = r.pieces;
        d["seconds"] = seconds;
        return d;
      },
      "input"_a, "output"_a = py::none(), "max_slope"_a = 10.0, "max_roughness"_a = 0.2,
      "window"_a = py::none(), "mask"_a = false, "threshold"_a = py::none(),
      "lander"_a = py::none(), "target"_a = py::none(), "margin"_a = 0.0, "simplify"_a = 0.05,
      "hazard_raster"_a = py::none(), "name"_a = "",
      "A DEM (or with mask=True a hazard raster) to a scenario, as `landsite terrain` does "
      "(docs/terrain.md): returns a dict with the scenario JSON text ('scenario') and the report "
      "(hazard cells, areas, added_pct, polygons, holes, vertices, counts per reason, seconds "
      "per stage); writes `output` and `hazard_raster` when given. lander: list of "
      "ConvexPolygon (default the four-legged one); window: default the lander's diameter.");
}
