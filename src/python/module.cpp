// The gaitlab Python module (docs/python.md): the library itself, not the
// executable. Each function maps its keywords onto the CLI command's own
// option definitions (python/keyword_options.hpp), calls the same library
// function the command calls and returns numpy arrays and dicts; errors
// arrive as Python exceptions with the CLI's messages. Long calls release
// the GIL; a study polls for Ctrl-C and stops cleanly.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <stdlib.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "experiments/first_step_analysis.hpp"
#include "experiments/study_run.hpp"
#include "experiments/study_runner.hpp"
#include "integrators/replay.hpp"
#include "io/atomic_file.hpp"
#include "io/file_error.hpp"
#include "io/plan_file.hpp"
#include "io/result_directory.hpp"
#include "io/trajectory_csv.hpp"
#include "model/dynamics.hpp"
#include "model/kinematics.hpp"
#include "model/units.hpp"
#include "options/feedback_options.hpp"
#include "options/first_step_options.hpp"
#include "options/integrator_options.hpp"
#include "options/option_error_text.hpp"
#include "options/parameter_file.hpp"
#include "options/study_file.hpp"
#include "python/arrays.hpp"
#include "python/keyword_options.hpp"
#include "results/first_step_files.hpp"
#include "results/study_directory.hpp"
#include "results/summary_csv.hpp"
#include "results/trials_csv.hpp"
#include "version.hpp"

namespace gaitlab::python {
namespace {

PyObject* g_file_error = nullptr;  // gaitlab.FileError, set at import

// f() with every error as the CLI prints it ("gaitlab optimize: ..."): a bad
// option or value is a ValueError, a bad input file gaitlab.FileError,
// anything else RuntimeError.
template <typename F>
auto as_python_errors(const std::string& command, F&& f) -> decltype(f()) {
  const std::string prefix = "gaitlab " + command + ": ";
  try {
    return f();
  } catch (const py::error_already_set&) {
    throw;
  } catch (const py::builtin_exception&) {
    throw;
  } catch (const po::error& e) {
    throw py::value_error(prefix + safe_what(e));
  } catch (const FileError& e) {
    PyErr_SetString(g_file_error, (prefix + e.what()).c_str());
    throw py::error_already_set();
  } catch (const std::invalid_argument& e) {
    throw py::value_error(prefix + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(prefix + e.what());
  }
}

ResultRecord python_record(const std::string& command, const std::vector<std::string>& tokens,
                           std::optional<std::uint64_t> seed = {},
                           std::vector<InputFile> inputs = {}) {
  ResultRecord r;
  r.version = kVersion;
  r.command = command;
  r.command_line = {"python", "gaitlab." + command};
  r.command_line.insert(r.command_line.end(), tokens.begin(), tokens.end());
  r.seed = seed;
  r.inputs = std::move(inputs);
  return r;
}

// A private directory under the system's temporary one, removed with it.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "gaitlab-python-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot make a temporary directory under " +
                               std::filesystem::temp_directory_path().string());
    }
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path.string() + ": cannot open for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- the model ------------------------------------------------------------

ModelParameters parameters_from(const py::dict& values) {
  ModelParameters p;
  for (const auto& [key, value] : values) {
    const std::string name = py::str(key);
    const ParameterField* field = nullptr;
    for (const ParameterField& f : all_parameter_fields()) {
      if (name == f.key) field = &f;
    }
    if (!field) {
      std::string known;
      for (const ParameterField& f : all_parameter_fields())
        known += (known.empty() ? "" : ", ") + std::string(f.key);
      throw py::value_error("gaitlab model: unknown parameter '" + name + "' (" + known + ")");
    }
    // A number, or a ValueError naming the parameter (issue 35, D11: pybind's
    // "Unable to cast Python instance" named none).
    try {
      p.*(field->member) = value.cast<double>();
    } catch (const py::cast_error&) {
      throw py::value_error("gaitlab model: parameter '" + name +
                            "' = " + py::repr(value).cast<std::string>() + " is not a number");
    }
  }
  as_python_errors("model", [&] {
    validate(p);
    return 0;
  });
  return p;
}

py::dict parameters_dict(const ModelParameters& p) {
  py::dict d;
  for (const ParameterField& f : all_parameter_fields()) d[f.key] = p.*(f.member);
  return d;
}

struct Model {
  FiveLinkModel model;
};

// Three joint arrays of one shape.
struct JointInputs {
  JointRows a, b, c;
};
JointInputs joint_inputs(const py::handle& a, const char* an, const py::handle& b, const char* bn,
                         const py::handle& c, const char* cn) {
  JointInputs in{joint_rows(a, an), joint_rows(b, bn), joint_rows(c, cn)};
  if (in.a.rows.size() != in.b.rows.size() || in.a.rows.size() != in.c.rows.size() ||
      in.a.single != in.b.single || in.a.single != in.c.single) {
    throw py::value_error(std::string(an) + ", " + bn + " and " + cn + " must have the same shape");
  }
  return in;
}

py::dict kinematics_dict(const FiveLinkModel& model, const py::handle& q_array) {
  const JointRows q = joint_rows(q_array, "q");
  std::vector<Vector2> knee1, hip, knee2, ankle2, toe2, com;
  for (const Vector5& row : q.rows) {
    const Landmarks l = landmark_positions(model, row);
    knee1.push_back(l.stance_knee);
    hip.push_back(l.hip);
    knee2.push_back(l.swing_knee);
    ankle2.push_back(l.swing_ankle);
    toe2.push_back(l.swing_toe);
    com.push_back(body_com(model, row));
  }
  py::dict d;
  const auto put = [&](const char* name, const std::vector<Vector2>& points) {
    py::array a = point_array(points);
    d[name] = q.single ? py::array(a[py::int_(0)]) : a;
  };
  put("stance_knee", knee1);
  put("hip", hip);
  put("swing_knee", knee2);
  put("swing_ankle", ankle2);
  put("swing_toe", toe2);
  put("com", com);
  return d;
}

py::dict trajectory_dict(const FiveLinkModel& model, const Trajectory& t) {
  std::vector<double> time;
  std::vector<Vector5> q, qd, qdd, torque;
  for (const TrajectorySample& s : t) {
    time.push_back(s.t);
    q.push_back(s.q);
    qd.push_back(s.qd);
    qdd.push_back(s.qdd);
    torque.push_back(s.torque);
  }
  py::dict d;
  d["t"] = number_array(time);
  d["q"] = joint_array(q, false);
  d["qd"] = joint_array(qd, false);
  d["qdd"] = joint_array(qdd, false);
  d["T"] = joint_array(torque, false);
  for (const ExtraColumn& c : gait_extra_columns(model, t))
    d[c.name.c_str()] = number_array(c.values);
  return d;
}

// ---- plans ----------------------------------------------------------------

// A plan as `gaitlab optimize` writes it: the two files' bytes, and the plan
// read from them (what replay and study run on).
struct Plan {
  PlanFile file;
  std::string summary_json;
  std::string trajectory_csv;
};

Plan load_plan(const std::filesystem::path& dir) {
  return as_python_errors("plan", [&] {
    Plan p{read_plan_file(dir), "", ""};
    const std::filesystem::path base = std::filesystem::is_directory(dir) ? dir : dir.parent_path();
    p.summary_json = file_text(base / "summary.json");
    p.trajectory_csv = file_text(base / "trajectory.csv");
    return p;
  });
}

void save_plan(const Plan& plan, const std::filesystem::path& dir) {
  as_python_errors("plan", [&] {
    ResultDirectory set(dir);
    write_file_atomically(set.path() / "summary.json",
                          [&](std::ostream& out) { out << plan.summary_json; });
    write_file_atomically(set.path() / "trajectory.csv",
                          [&](std::ostream& out) { out << plan.trajectory_csv; });
    set.commit();
    return 0;
  });
}

Plan optimize(std::optional<double> speed, std::optional<std::string> problem,
              std::optional<Model> model, int samples, const py::kwargs& keywords) {
  py::dict all(keywords);
  if (speed) all["speed"] = *speed;
  if (problem) all["problem"] = *problem;
  return as_python_errors("optimize", [&] {
    po::options_description options;
    options.add(first_step_problem_options()).add(solver_options());
    const std::vector<std::string> tokens = keyword_tokens(options, all);
    const po::variables_map vm = parse_tokens(options, tokens);
    require(samples >= 2 && samples <= 1'000'000, "samples", "must be in 2..1000000");
    const FirstStepProblem first_step(with_foot_options(vm, model ? model->model : FiveLinkModel()),
                                      first_step_definition_from(vm));
    const SolverOptions solver = solver_options_from(vm);
    const MultiStartSettings starts = multistart_settings_from(vm);
    const auto began = std::chrono::steady_clock::now();
    std::optional<FirstStepSolution> solution;
    {
      py::gil_scoped_release release;
      solution = solve_first_step(first_step, solver, starts);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    // Written as the CLI writes it, then read back: the plan, its summary
    // and trajectory are the CLI's, byte for byte.
    const ScratchDirectory scratch;
    write_first_step_result(scratch.path(), python_record("optimize", tokens, starts.seed),
                            first_step, *solution, analyse_first_step(first_step, *solution),
                            solver, starts, seconds, samples);
    return load_plan(scratch.path());
  });
}

// ---- replays --------------------------------------------------------------

struct Replay {
  FiveLinkModel model;
  ReplaySettings settings;
  ReplayResult result;
  std::optional<NumericalFloor> floor;
  std::optional<double> integration_error;  // rad
};

Replay run_replay(const Plan& plan, bool with_floor, const py::kwargs& keywords) {
  return as_python_errors("replay", [&] {
    po::options_description options = replay_options(ReplaySettings{}, "Hz");
    options.add(feedback_options());
    const po::variables_map vm = parse_tokens(options, keyword_tokens(options, keywords));
    Replay r{FiveLinkModel(plan.file.model), replay_settings_from(vm), {}, {}, {}};
    r.settings.feedback = feedback_settings_from(vm);
    py::gil_scoped_release release;
    r.result = replay(r.model, plan.file.plan, r.settings);
    if (with_floor) {
      // As `gaitlab replay`: this run against 100x tighter tolerances, and
      // the exact-input floor.
      ReplaySettings tight = r.settings;
      tight.integrator = tightened(r.settings.integrator, 100);
      r.integration_error = angle_difference(r.result, replay(r.model, plan.file.plan, tight));
      r.floor = numerical_floor(r.model, plan.file.plan, r.settings, 100);
    }
    return r;
  });
}

py::dict deviation_dict(const ReplayDeviation& d) {
  std::vector<Vector5> deg;
  std::vector<double> max_deg;
  for (const Vector5& a : d.angle) {
    deg.push_back(a * kDegPerRad);
    max_deg.push_back(a.cwiseAbs().maxCoeff() * kDegPerRad);
  }
  py::dict out;
  out["t"] = number_array(d.t);
  out["dth_deg"] = joint_array(deg, false);
  out["hip_m"] = point_array(d.hip);
  out["swing_ankle_m"] = point_array(d.swing_ankle);
  out["max_dth_deg"] = number_array(max_deg);
  return out;
}

// ---- studies --------------------------------------------------------------

// A study's definition from a dict of sections, written as the INI text a
// study file holds ({"study": {...}, "arm.white": {...}}).
// A study dict's sections as a study file would hold them: each value the
// text of its entry (a list or tuple comma-separated, a bool true/false).
IniSections study_dict_sections(const py::dict& sections) {
  std::vector<std::pair<std::string, IniSections::Entries>> out;
  for (const auto& [name, keys] : sections) {
    const std::string section = py::str(name).cast<std::string>();
    if (!py::isinstance<py::dict>(keys)) {
      throw py::value_error("gaitlab study: section '" + section + "' must be a dict of keys");
    }
    IniSections::Entries entries;
    for (const auto& [key, value] : keys.cast<py::dict>()) {
      std::string v;
      if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
        for (const py::handle& item : value)
          v += (v.empty() ? "" : ", ") + py::repr(item).cast<std::string>();
      } else if (py::isinstance<py::str>(value)) {
        v = value.cast<std::string>();
      } else if (py::isinstance<py::bool_>(value)) {
        v = value.cast<bool>() ? "true" : "false";
      } else {
        v = py::repr(value).cast<std::string>();
      }
      if (v.find('\n') != std::string::npos) {  // its messages would span lines
        throw py::value_error("gaitlab study: [" + section + "] " +
                              py::str(key).cast<std::string>() + " holds a line break");
      }
      entries.emplace_back(py::str(key).cast<std::string>(), v);
    }
    out.emplace_back(section, std::move(entries));
  }
  return IniSections("study dict", std::move(out));
}

py::dict table_columns(const StudyTable& t) {
  py::dict columns;
  for (std::size_t c = 0; c < t.table.columns.size(); ++c) {
    py::list values;
    for (const auto& row : t.table.rows) values.append(py::str(row[c]));
    const char* kind = t.kinds[c] == ColumnKind::text      ? "text"
                       : t.kinds[c] == ColumnKind::integer ? "integer"
                                                           : "number";
    columns[t.table.columns[c].c_str()] = py::make_tuple(kind, values);
  }
  return columns;
}

// Runs f on a worker thread while this (the Python) thread, without the
// GIL, waits for it and checks for signals every 50 ms; on Ctrl-C it sets
// `cancel`, waits for the worker to stop and raises KeyboardInterrupt.
template <typename F>
void run_interruptibly(std::atomic<bool>& cancel, F&& f) {
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false, interrupted = false;
  std::exception_ptr error;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        f();
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_all();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!done) {
      finished.wait_for(lock, std::chrono::milliseconds(50));
      if (done || interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) interrupted = true;  // the exception stays set
      }
      if (interrupted) cancel = true;
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
}

py::dict run_study(const py::object& config, std::optional<int> trials, unsigned threads,
                   const py::object& plan, const std::optional<std::filesystem::path>& out) {
  return as_python_errors("study", [&] {
    const ScratchDirectory scratch;
    std::filesystem::path file;
    std::optional<IniSections> dict;
    if (py::isinstance<py::dict>(config)) {
      dict = study_dict_sections(config.cast<py::dict>());
    } else if (py::isinstance<py::str>(config) || py::hasattr(config, "__fspath__")) {
      file = config.cast<std::filesystem::path>();
    } else {
      // Issue 35, D11: pybind's "Unable to cast Python instance" named no
      // argument.
      throw py::type_error(
          "gaitlab.study: config must be a study file's path (str or "
          "os.PathLike) or a dict of its sections, not " +
          py::str(py::type::of(config).attr("__name__")).cast<std::string>());
    }
    StudyOverrides overrides;
    if (trials) {
      require(*trials >= 1, "trials", "must be at least 1");
      overrides.trials = *trials;
    }
    std::optional<Plan> given_plan;
    if (!plan.is_none()) {
      if (py::isinstance<Plan>(plan)) {
        given_plan = plan.cast<Plan>();
        // The study file's plan source is replaced (and never read).
        overrides.plan = scratch.path() / "plan";
      } else {
        overrides.plan = plan.cast<std::filesystem::path>();
      }
    }
    const StudyFile definition =
        dict ? load_study(*dict, "study", overrides) : load_study_file(file, overrides);
    const bool from_dict = dict.has_value();
    const StudyDefinition& study = definition.study;
    std::vector<InputFile> inputs;
    if (!from_dict) inputs.push_back(input_file("study_file", file));
    ResultRecord record = python_record("study", {}, study.seed, inputs);
    std::optional<ResultDirectory> set;
    std::vector<InputPath> reads;
    if (!from_dict) reads.push_back({"study_file", file});
    if (definition.plan.directory) reads.push_back({"plan", *definition.plan.directory});
    if (out) set.emplace(*out, reads);
    const std::filesystem::path work = set ? set->path() : scratch.path() / "study";
    std::optional<PlanFile> plan_read;
    if (given_plan) {
      plan_read = given_plan->file;
      record.inputs.push_back({"plan", "(a gaitlab.Plan)", sha1_hex(given_plan->summary_json)});
    } else {
      plan_read =
          definition.plan.directory
              ? read_plan_file(*definition.plan.directory)
              : write_study_plan(work, record, solve_study_plan(definition.plan.speed.value()));
      InputFile plan_input = input_file("plan", plan_read->file);
      if (set && !definition.plan.directory)
        plan_input.path = set->final_path_of(plan_read->file).string();
      record.inputs.push_back(plan_input);
    }
    const PlanFile& plan_file = *plan_read;
    const StudyContext context(FiveLinkModel(plan_file.model), plan_file.plan, study,
                               plan_file.continuation);
    RunSettings run;
    run.threads = threads;
    std::atomic<bool> cancel{false};
    run.cancel = &cancel;
    std::vector<TrialRecord> records;
    const auto began = std::chrono::steady_clock::now();
    run_interruptibly(cancel, [&] { records = run_trials(context, run); });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    if (set) {
      write_study_directory(set->path(), record, context, run, [&](const StudyRecordSink& sink) {
        return study_outcome(context, records, seconds, sink);
      });
      set->commit();
    }
    py::dict result;
    result["trials"] = table_columns(trials_table(records));
    result["summary"] = table_columns(summary_table(summarize(records)));
    result["name"] = study.name;
    result["seconds"] = seconds;
    result["plan_tf"] = plan_file.plan.duration();
    return result;
  });
}

}  // namespace

PYBIND11_MODULE(_gaitlab, m) {
  m.doc() =
      "gaitlab's library: the five-link walking model, the paper's optimizer, direct "
      "dynamics and sensitivity studies (docs/python.md)";
  m.attr("__version__") = kVersion;
  static py::exception<FileError> file_error(m, "FileError", PyExc_RuntimeError);
  g_file_error = file_error.ptr();

  m.def(
      "default_parameters", [] { return parameters_dict(ModelParameters{}); },
      "The paper's parameters (spec, 'Links') as a dict: L* and D* in m, M* in kg, I* in "
      "kg m^2 (about the COM), g in m/s^2, heel0 and heel5 in m, mu (friction) unitless.");
  m.def(
      "parameter_units",
      [] {
        py::dict d;
        for (const ParameterField& f : all_parameter_fields())
          d[f.key] = py::make_tuple(f.unit, f.meaning);
        return d;
      },
      "Each parameter's unit and meaning: {name: (unit, meaning)}.");

  py::class_<Model>(m, "Model",
                    "The five-link model. Model() is the paper's; Model({'M6': 60.0}) overrides "
                    "some parameters (keys as default_parameters(); SI units); Model.from_file "
                    "reads the [model] section of an INI file. Angles q are the spec's absolute "
                    "angles (th1, th2, th3, th4, th6) in rad, torques T in the order T1, T2, T3, "
                    "T4, T6 in N m.")
      .def(py::init([](std::optional<py::dict> parameters) {
             return Model{
                 FiveLinkModel(parameters ? parameters_from(*parameters) : ModelParameters{})};
           }),
           py::arg("parameters") = py::none())
      .def_static(
          "from_file",
          [](const std::filesystem::path& path) {
            return as_python_errors(
                "model", [&] { return Model{FiveLinkModel(read_parameter_file(path))}; });
          },
          py::arg("path"), "The model of an INI parameter file's [model] section.")
      .def_property_readonly(
          "parameters", [](const Model& self) { return parameters_dict(self.model.parameters()); },
          "The parameters as a dict (SI units).")
      .def(
          "inverse_dynamics",
          [](const Model& self, const py::object& q, const py::object& qd, const py::object& qdd) {
            const JointInputs in = joint_inputs(q, "q", qd, "qd", qdd, "qdd");
            std::vector<Vector5> out(in.a.rows.size());
            {
              py::gil_scoped_release release;
              for (std::size_t i = 0; i < out.size(); ++i)
                out[i] = inverse_dynamics(self.model, in.a.rows[i], in.b.rows[i], in.c.rows[i]);
            }
            return joint_array(out, in.a.single);
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"),
          "Joint torques T (N m) of angles q (rad), rates qd (rad/s) and accelerations qdd "
          "(rad/s^2): arrays of shape (n, 5) or (5,).")
      .def(
          "forward_dynamics",
          [](const Model& self, const py::object& q, const py::object& qd,
             const py::object& torques) {
            const JointInputs in = joint_inputs(q, "q", qd, "qd", torques, "T");
            std::vector<Vector5> out(in.a.rows.size());
            {
              py::gil_scoped_release release;
              for (std::size_t i = 0; i < out.size(); ++i)
                out[i] = forward_dynamics(self.model, in.a.rows[i], in.b.rows[i], in.c.rows[i]);
            }
            return joint_array(out, in.a.single);
          },
          py::arg("q"), py::arg("qd"), py::arg("T"),
          "Accelerations qdd (rad/s^2) of angles q, rates qd and joint torques T (N m).")
      .def(
          "kinematics",
          [](const Model& self, const py::object& q) { return kinematics_dict(self.model, q); },
          py::arg("q"),
          "Points of the model at angles q, in m with the stance ankle at the origin: "
          "stance_knee, hip, swing_knee, swing_ankle, swing_toe and the body's com, each (n, 2).");

  py::class_<Plan>(m, "Plan",
                   "An optimized first step, as `gaitlab optimize` writes it (summary.json and "
                   "trajectory.csv). Plan.load(dir) reads such a directory; save(dir) writes one.")
      .def_static("load", &load_plan, py::arg("dir"))
      .def("save", &save_plan, py::arg("dir"),
           "Writes summary.json and trajectory.csv to dir as one set (docs/reliability.md).")
      .def_property_readonly(
          "duration", [](const Plan& p) { return p.file.plan.duration(); }, "tf, s")
      .def_property_readonly("model",
                             [](const Plan& p) { return Model{FiveLinkModel(p.file.model)}; })
      .def_readonly("summary_json", &Plan::summary_json)
      .def_readonly("trajectory_csv", &Plan::trajectory_csv)
      .def(
          "trajectory",
          [](const Plan& p, int points) {
            return as_python_errors("plan", [&] {
              require(points >= 2 && points <= 1'000'000, "points", "must be in 2..1000000");
              const FiveLinkModel model(p.file.model);
              return trajectory_dict(
                  model, with_inverse_dynamics_torques(model, p.file.plan.sample(points)));
            });
          },
          py::arg("points") = 201,
          "The first step at `points` uniform times: t, q, qd, qdd, T (inverse dynamics) and the "
          "gait columns X1, X2, Y1, Ytoe.");

  m.def("optimize", &optimize, py::arg("speed") = py::none(), py::arg("problem") = py::none(),
        py::arg("model") = py::none(), py::arg("samples") = 201,
        "The paper's first step at one speed, as `gaitlab optimize`: every other keyword is "
        "one of its options (starts=8, solver='slsqp', fourier_terms=2, ...; "
        "`gaitlab optimize --help`). Returns a Plan; plan.feasible says whether its best "
        "point meets the constraints. Releases the GIL while it solves.");

  py::class_<Replay>(m, "Replay",
                     "A replay of a plan, open loop or with feedback (gaitlab replay).")
      .def_property_readonly(
          "status",
          [](const Replay& r) { return simulation_status_name(r.result.simulation.status); })
      .def_property_readonly("message", [](const Replay& r) { return r.result.simulation.message; })
      .def_property_readonly(
          "trajectory",
          [](const Replay& r) { return trajectory_dict(r.model, r.result.simulation.trajectory); },
          "The simulated motion: t, q, qd, qdd (computed), T (applied), X1, X2, Y1, Ytoe.")
      .def_property_readonly(
          "deviation", [](const Replay& r) { return deviation_dict(r.result.deviation); },
          "From the plan: t, dth_deg (n, 5), hip_m and swing_ankle_m (n, 2), max_dth_deg.")
      .def_property_readonly("events",
                             [](const Replay& r) {
                               py::list events;
                               for (const Event& e : r.result.simulation.events) {
                                 py::dict d;
                                 d["event"] = event_name(e.kind);
                                 d["t"] = e.t;
                                 d["q"] = joint_array({e.q}, true);
                                 d["qd"] = joint_array({e.qd}, true);
                                 events.append(d);
                               }
                               return events;
                             })
      .def_property_readonly(
          "first_exceeds_s",
          [](const Replay& r) {
            py::dict d;
            for (std::size_t k = 0; k < kDeviationThresholdsDeg.size(); ++k)
              d[py::float_(kDeviationThresholdsDeg[k])] = r.result.first_exceeds[k];
            return d;
          },
          "{threshold deg: first time (s) the largest joint deviation exceeds it, or None}")
      .def_property_readonly(
          "max_deviation_deg",
          [](const Replay& r) { return r.result.max_angle_deviation * kDegPerRad; })
      .def_property_readonly(
          "final_deviation_deg",
          [](const Replay& r) { return r.result.final_angle_deviation * kDegPerRad; })
      .def_property_readonly(
          "floor",
          [](const Replay& r) -> py::object {
            if (!r.floor) return py::none();
            py::dict d;
            d["final_deviation_deg"] = r.floor->final_deviation * kDegPerRad;
            d["max_deviation_deg"] = r.floor->max_deviation * kDegPerRad;
            d["tight_final_deviation_deg"] = r.floor->tight_final_deviation * kDegPerRad;
            d["integration_error_deg"] = *r.integration_error * kDegPerRad;
            return d;
          },
          "The numerical floor beside the deviation (as gaitlab replay): the "
          "exact-input replay at these settings and at rtol/100, and this run "
          "against itself at rtol/100 (deg).")
      .def_property_readonly(
          "feedback",
          [](const Replay& r) -> py::object {
            if (!r.result.feedback) return py::none();
            const FeedbackSummary& f = *r.result.feedback;
            py::dict d;
            d["law"] = feedback_law_name(r.settings.feedback.law);
            d["torque_share"] = f.torque_share;
            d["peak_feedback_Nm"] = f.peak_feedback;
            d["saturated_share"] =
                py::cast(std::vector<double>(f.saturated_share.begin(), f.saturated_share.end()));
            return d;
          },
          "With feedback= (pd, computed_torque): the loop's share of the plan's torque (RMS), "
          "its peak and the share of samples at the torque limit per joint; else None.")
      .def_property_readonly("stats", [](const Replay& r) {
        py::dict d;
        d["steps"] = r.result.simulation.stats.steps;
        d["rhs_evaluations"] = r.result.simulation.stats.rhs_evaluations;
        d["jacobian_evaluations"] = r.result.simulation.stats.jacobian_evaluations;
        d["seconds"] = r.result.simulation.seconds;
        return d;
      });

  m.def("replay", &run_replay, py::arg("plan"), py::arg("floor") = true,
        "A plan's torques drive the model, as `gaitlab replay`: keywords are its options "
        "(input='exact'|'sampled', fs=100, interp='cubic', rtol=1e-9, method='erk', "
        "feedback='none'|'pd'|'computed_torque', omega=10, delay=0, ...). floor=False skips "
        "the two extra runs of the numerical floor. Releases the GIL.");

  m.def("_study", &run_study, py::arg("config"), py::arg("trials") = py::none(),
        py::arg("threads") = 0u, py::arg("plan") = py::none(), py::arg("out") = py::none());
}

}  // namespace gaitlab::python
