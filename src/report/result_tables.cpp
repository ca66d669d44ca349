#include "report/result_tables.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "io/json_file.hpp"
#include "io/numeric_csv.hpp"
#include "io/plan_file.hpp"
#include "io/result_record.hpp"
#include "io/text_csv.hpp"
#include "model/types.hpp"
#include "report/recorded_settings.hpp"
#include "report/study_summary.hpp"

namespace gaitlab {
namespace {

namespace fs = std::filesystem;

std::optional<double> number(const Json& j) {
  if (j.is_number()) return j.get<double>();
  return std::nullopt;
}

// A result file's JSON and its record, read once (the record's one reader).
struct ResultFile {
  Json json;
  ResultRecord record;
  explicit ResultFile(const fs::path& file)
      : json(read_json_file(file)), record(read_record(json, file.string())) {}
};

// The floors study.json records, in deg: the exact-input replay at the
// study's settings and at rtol/100, as a table's note says them.
std::string integration_floor_note(const Json& record) {
  if (!record.contains("floors") || !record["floors"].contains("integration")) return "";
  const Json& f = record["floors"]["integration"];
  return "Numerical floor: the exact-input replay of the plan ends " +
         significant(number(f["at_settings"]["final_deg"]), 2) +
         " deg off it at the study's rtol " + significant(number(f["at_settings"]["rtol"]), 1) +
         " and " + significant(number(f["tightened"]["final_deg"]), 2) + " deg at rtol " +
         significant(number(f["tightened"]["rtol"]), 1) + ". ";
}

// An inverse arm's unperturbed (noise-free) error, from study.json's floors.
std::optional<double> unperturbed(const Json& record, const std::string& arm,
                                  const std::string& metric) {
  if (!record.contains("floors")) return std::nullopt;
  const Json& u = record["floors"]["unperturbed"];
  if (!u.contains(arm) || !u[arm].contains(metric)) return std::nullopt;
  return number(u[arm][metric]);
}

const char* const kJoints[] = {"T1", "T2", "T3", "T4", "T6"};

// The joint with the largest median RMS error relative to its own peak, as
// "T1 0.79".
std::string worst_joint(const StudySummary& s, const std::string& arm, double level) {
  std::optional<double> worst;
  std::string name;
  for (const char* j : kJoints) {
    const std::optional<double> v =
        s.get(arm, level, "own_relative_rms_error_" + std::string(j), "median");
    if (v && (!worst || *v > *worst)) {
      worst = v;
      name = j;
    }
  }
  return worst ? name + " " + significant(worst, 3) : "-";
}

}  // namespace

Table speed_sweep_table(const fs::path& dir) {
  const NumericTable t = read_numeric_csv(dir / "sweep.csv");
  const ResultFile file(dir / "sweep.json");
  Table out{"speed_sweep",
            "First step at each speed (the paper's 1.0-2.5 m/s)",
            {"v (m/s)", "tf (s)", "step length X2(tf) (m)", "J (N^2 m s)", "T1 (N m)", "T2 (N m)",
             "T3 (N m)", "T4 (N m)", "T6 (N m)", "feasible", "highest toe (m)", "toe clearance (m)",
             "thigh flexion (deg)", "outside human"},
            {},
            ""};
  const auto col = [&](const std::string& name) { return *t.column_index(name); };
  // Plausibility columns: absent from sweeps written before they were.
  const auto optional = [&](std::span<const double> r, const char* name, int digits) {
    const std::optional<std::size_t> c = t.column_index(name);
    return c ? significant(r[*c], digits) : std::string("-");
  };
  for (const std::span<const double> r : t.rows()) {
    std::vector<std::string> row{format_double(r[col("speed")]), significant(r[col("tf")]),
                                 significant(r[col("step_length")]), significant(r[col("J")])};
    for (const char* c : {"T1_peak", "T2_peak", "T3_peak", "T4_peak", "T6_peak"}) {
      row.push_back(significant(r[col(c)]));
    }
    row.push_back(r[col("feasible")] == 1.0 ? "yes" : "no");
    row.push_back(optional(r, "highest_swing_toe", 3));
    row.push_back(optional(r, "lowest_toe_clearance", 2));
    row.push_back(optional(r, "swing_thigh_flexion", 3));
    row.push_back(optional(r, "outside_human", 2));
    out.rows.push_back(std::move(row));
  }
  const Json& solver = file.record.settings.at("solver");
  out.note =
      "Units as headed; T columns are peak |T| over the step; outside human: how many "
      "of the plausibility items (sweep.csv, docs/optimizer.md) lie outside the gait "
      "literature's ranges. Solver " +
      solver.at("name").get<std::string>() + ", " + std::to_string(solver.at("starts").get<int>()) +
      " starts per speed. " + provenance_text(file.record, "From gaitlab sweep");
  return out;
}

Table optimizer_table(const std::vector<fs::path>& dirs) {
  Table out{"optimizers",
            "Solvers on the first step",
            {"solver", "constraints", "status", "J (N^2 m s)", "tf (s)", "violation", "evaluations",
             "wall time (s)"},
            {},
            ""};
  std::set<std::string> versions;
  for (const fs::path& dir : dirs)
    named_with_file(dir / "summary.json", [&] {
      // The plan as every other command reads it, refused the same way
      // (issue 35, D8: tables took a duration of 0 or 1e308, M1 = 0).
      read_plan_file(dir);
      const ResultFile file(dir / "summary.json");
      const Json& s = file.json;
      const Json& solver = file.record.settings.at("solver");
      const std::string name = solver.at("name").get<std::string>();
      const bool simplex = name == "neldermead" || name == "sbplx";
      std::string constraints = simplex ? solver.at("constraints").get<std::string>() : "native";
      if (simplex && solver.at("restarts").get<int>() > 0) {
        constraints += ", " + std::to_string(solver.at("restarts").get<int>()) + " restarts";
      }
      const Json& r = s.at("result");
      out.rows.push_back(
          {name, constraints, r.at("status").get<std::string>(), significant(number(r.at("cost"))),
           significant(number(s.at("step").at("tf"))), significant(number(r.at("violation")), 2),
           significant(number(r.at("evaluations"))), significant(number(r.at("wall_time_s")), 3)});
      versions.insert(file.record.version);
    });
  std::string v;
  for (const std::string& x : versions) v += (v.empty() ? "" : ", ") + x;
  out.note =
      "J = (1/d) int sum T^2 dt; violation in m, rad or m/s (tolerance 1e-6); evaluations over "
      "all starts; wall time of the whole multi-start run. From gaitlab optimize, one directory "
      "per solver; gaitlab " +
      v + ".";
  return out;
}

Table integrator_table(const std::vector<fs::path>& dirs) {
  Table out{"integrators",
            "Exact-torque replays of the plan by integrator",
            {"method", "rtol", "steps", "RHS evaluations", "Jacobians", "wall time (ms)",
             "deviation at end (deg)", "end (s)", "first > 1 deg (s)"},
            {},
            ""};
  std::set<std::string> versions;
  std::vector<std::pair<std::pair<std::string, double>, std::vector<std::string>>> keyed;
  for (const fs::path& dir : dirs)
    named_with_file(dir / "replay.json", [&] {
      const ResultFile file(dir / "replay.json");
      const Json& r = file.json;
      const Json& integrator = file.record.settings.at("replay").at("integrator");
      const std::string method = recorded_integrator_label(integrator);
      const Json& sim = r.at("simulation");
      const Json& stats = sim.at("stats");
      const Json& dev = r.at("deviation");
      keyed.push_back({{method, -integrator.at("rtol").get<double>()},
                       {method, significant(number(integrator.at("rtol")), 1),
                        significant(number(stats.at("steps"))),
                        significant(number(stats.at("rhs_evaluations"))),
                        significant(number(stats.at("jacobian_evaluations"))),
                        significant(number(sim.at("wall_time_s")).value_or(0) * 1e3, 3),
                        significant(number(dev.at("final_angle_deg")), 3),
                        significant(number(sim.at("end_time"))),
                        significant(number(dev.at("first_exceeds_s").at("1_deg")), 3)}});
      versions.insert(file.record.version);
    });
  // By method, then from the loosest tolerance to the tightest.
  std::sort(keyed.begin(), keyed.end());
  for (auto& [key, row] : keyed) out.rows.push_back(std::move(row));
  std::string v;
  for (const std::string& x : versions) v += (v.empty() ? "" : ", ") + x;
  out.note =
      "Deviation: the largest joint-angle difference from the plan at the run's end; wall time of "
      "one CLI run. From gaitlab replay, one directory per method and tolerance; gaitlab " +
      v + ".";
  return out;
}

Table direct_sensitivity_table(const fs::path& dir) {
  const StudySummary s(dir);
  // A study run with linear = on has the linear theory's rows beside the
  // Monte Carlo's (docs/sensitivity.md): shown in three more columns.
  bool linear = false;
  for (const std::string& arm : s.arms_on("direct")) {
    for (double level : s.levels)
      linear = linear || s.get(arm, level, "linear_exceeds_1deg", "rate");
  }
  Table out{
      "direct_sensitivity",
      "Direct dynamics under perturbation",
      {"perturbation", "level", "any violation (rate [95% CI])", "fall (rate)",
       "median t to violation (s)", "median t > 1 deg (s)", "max deviation median (deg)",
       "max deviation p95 (deg)"},
      {},
      integration_floor_note(s.record) +
          s.note(std::string("times in s from the start of the step, deviations in deg; rates are "
                             "fractions of trials") +
                 (linear ? "; linear: the prediction of the linearised dynamics (gaitlab "
                           "sensitivity), deviation at 25 % of tf as Monte Carlo / linear "
                           "medians"
                         : ""))};
  if (linear) {
    out.header.insert(out.header.end(),
                      {"median t > 1 deg, linear (s)", "deviation at 25 % tf, MC / linear (deg)"});
  }
  if (s.record.contains("floors") && s.record["floors"].contains("integration")) {
    const Json& f = s.record["floors"]["integration"];
    for (const char* which : {"at_settings", "tightened"}) {
      const std::string label = std::string("numerical floor (exact input, rtol ") +
                                significant(number(f[which]["rtol"]), 1) + ")";
      const std::string deviation = significant(number(f[which]["max_deg"]), 2);
      out.rows.push_back({label, "-", "-", "-", "-", "-", deviation, deviation});
      if (linear) out.rows.back().insert(out.rows.back().end(), {"-", "-"});
    }
  }
  for (const std::string& arm : s.arms_on("direct")) {
    for (double level : s.levels) {
      out.rows.push_back({arm, format_double(level),
                          rate_with_interval(s.get(arm, level, "any_violation", "rate"),
                                             s.get(arm, level, "any_violation", "rate_low"),
                                             s.get(arm, level, "any_violation", "rate_high")),
                          rate(s.get(arm, level, "fall", "rate")),
                          significant(s.get(arm, level, "any_violation", "median"), 3),
                          significant(s.get(arm, level, "exceeds_1deg", "median"), 3),
                          significant(s.get(arm, level, "max_deviation_deg", "median"), 3),
                          significant(s.get(arm, level, "max_deviation_deg", "p95"), 3)});
      if (linear) {
        out.rows.back().push_back(
            significant(s.get(arm, level, "linear_exceeds_1deg", "median"), 3));
        out.rows.back().push_back(
            significant(s.get(arm, level, "deviation_deg_at_25pct_tf", "median"), 3) + " / " +
            significant(s.get(arm, level, "linear_deviation_deg_at_25pct_tf", "median"), 3));
      }
    }
  }
  return out;
}

Table inverse_sensitivity_table(const fs::path& dir) {
  const StudySummary s(dir);
  Table out{
      "inverse_sensitivity",
      "Inverse dynamics from noisy kinematics",
      {"level", "method"},
      {},
      s.note("Tj: the joint's RMS torque error in N m over the step, and in parentheses "
             "relative to that joint's own peak |T| in the plan (medians over trials); "
             "relative RMS: the largest joint RMS error / the plan's largest |T|, over the "
             "step and over its interior (" +
             s.record.value("measured_record", Json::object()).value("interior", std::string("?")) +
             "); worst joint by its own peak; level 'noise-free': the estimate from exact "
             "samples, the method's own floor")};
  for (const char* j : kJoints) out.header.push_back(std::string(j) + " RMS (N m, / peak)");
  out.header.insert(out.header.end(), {"relative RMS median", "relative RMS p95",
                                       "interior relative RMS median", "worst joint (/ peak)"});
  const auto joint_cells = [&](std::vector<std::string>& row, const std::string& arm,
                               double level) {
    for (const char* j : kJoints) {
      row.push_back(
          significant(s.get(arm, level, "rms_error_" + std::string(j) + "_Nm", "median"), 3) +
          " (" +
          significant(s.get(arm, level, "own_relative_rms_error_" + std::string(j), "median"), 2) +
          ")");
    }
  };
  for (const std::string& arm : s.arms_on("inverse")) {
    if (!unperturbed(s.record, arm, "relative_rms_error")) continue;
    std::vector<std::string> row{"noise-free", arm};
    const Json& u = s.record["floors"]["unperturbed"][arm];
    for (std::size_t k = 0; k < 5; ++k) {
      row.push_back(significant(number(u["rms_error_Nm"][k]), 3) + " (" +
                    significant(number(u["own_relative_rms_error"][k]), 2) + ")");
    }
    row.insert(row.end(),
               {significant(unperturbed(s.record, arm, "relative_rms_error"), 3), "-",
                significant(unperturbed(s.record, arm, "interior_relative_rms_error"), 3),
                significant(unperturbed(s.record, arm, "worst_joint_relative_rms_error"), 3)});
    out.rows.push_back(std::move(row));
  }
  for (double level : s.levels) {
    for (const std::string& arm : s.arms_on("inverse")) {
      std::vector<std::string> row{format_double(level), arm};
      joint_cells(row, arm, level);
      row.push_back(significant(s.get(arm, level, "relative_rms_error", "median"), 3));
      row.push_back(significant(s.get(arm, level, "relative_rms_error", "p95"), 3));
      row.push_back(significant(s.get(arm, level, "interior_relative_rms_error", "median"), 3));
      row.push_back(worst_joint(s, arm, level));
      out.rows.push_back(std::move(row));
    }
  }
  return out;
}

Table paired_table(const fs::path& dir) {
  const StudySummary s(dir);
  Table out{"paired",
            "Direct and inverse dynamics at matched noise",
            {"level"},
            {},
            integration_floor_note(s.record) +
                s.note("level = noise sigma / the signal's RMS (torques for the direct side, "
                       "angle excursions for the inverse side); times in s; relative torque "
                       "error as in the inverse table; worst joint: the largest median RMS error "
                       "relative to that joint's own peak |T|")};
  const std::vector<std::string> direct = s.arms_on("direct"), inverse = s.arms_on("inverse");
  for (const std::string& a : direct) {
    out.header.insert(out.header.end(), {a + ": violation rate", a + ": median t > 1 deg (s)",
                                         a + ": median t to violation (s)"});
  }
  for (const std::string& a : inverse) {
    out.header.insert(out.header.end(), {a + ": relative RMS error", a + ": worst joint"});
  }
  for (double level : s.levels) {
    std::vector<std::string> row{format_double(level)};
    for (const std::string& a : direct) {
      row.push_back(rate_with_interval(s.get(a, level, "any_violation", "rate"),
                                       s.get(a, level, "any_violation", "rate_low"),
                                       s.get(a, level, "any_violation", "rate_high")));
      row.push_back(significant(s.get(a, level, "exceeds_1deg", "median"), 3));
      row.push_back(significant(s.get(a, level, "any_violation", "median"), 3));
    }
    for (const std::string& a : inverse) {
      row.push_back(significant(s.get(a, level, "relative_rms_error", "median"), 3));
      row.push_back(worst_joint(s, a, level));
    }
    out.rows.push_back(std::move(row));
  }
  return out;
}

namespace {

// An arm's perturbation as recorded (its settings without its name and loop).
Json perturbation_of(Json arm) {
  arm.erase("name");
  arm.erase("feedback");
  return arm;
}

// The paired table's column from a gain scan of the same perturbation: the
// least omega without delay at each matched level ("-" where the scan has no
// such level, "> max" where no omega of its grid holds the step).
void add_least_omega_columns(Table& paired, const fs::path& study_dir,
                             const std::vector<fs::path>& scans) {
  const Json study =
      read_json_file(study_dir / "study.json").at("record").at("settings").at("study");
  for (const fs::path& scan_dir : scans) {
    const Json scan_json = read_json_file(scan_dir / "scan.json");
    const Json& settings = scan_json.at("record").at("settings");
    const TextTable w = read_text_csv(scan_dir / "window.csv");
    const std::vector<double> omegas = settings.at("scan").at("omegas_rad_per_s");
    const std::string law = settings.at("scan").at("feedback").at("law");
    // The same direct side: its torque input, sampling, integrator and events.
    bool same_replay = true;
    for (const char* key : {"fs", "torque_input", "interpolation", "integrator", "events"}) {
      same_replay =
          same_replay && study.value(key, Json()) == settings.at("study").value(key, Json());
    }
    if (!same_replay) continue;
    for (const Json& mine : study.at("arms")) {
      if (mine.at("side") != "direct") continue;
      for (const Json& theirs : settings.at("study").at("arms")) {
        if (perturbation_of(mine) != perturbation_of(theirs)) continue;
        paired.header.push_back(mine.at("name").get<std::string>() + ": least omega, " + law +
                                ", no delay (rad/s; " + scan_dir.filename().string() + ")");
        for (std::vector<std::string>& row : paired.rows) {
          std::string cell = "-";
          for (const auto& r : w.rows) {
            if (r[w.column("arm")] != theirs.at("name").get<std::string>() ||
                std::stod(r[w.column("level")]) != std::stod(row[0]) ||
                std::stod(r[w.column("delay_s")]) != 0) {
              continue;
            }
            cell = r[w.column("least_omega")].empty()
                       ? "> " + significant(omegas.back(), 3)
                       : significant(std::stod(r[w.column("least_omega")]), 3);
          }
          row.push_back(cell);
        }
        paired.note += " Least omega: from gain-scan " + scan_dir.filename().string() +
                       " of the same perturbation (docs/feedback.md).";
      }
    }
  }
}

// parameters.csv's unit as the table's "per 1 % of" column.
std::string per_percent_of(const std::string& unit) {
  if (unit == "1 % of the joint's RMS torque") return "its RMS torque";
  if (unit == "1 % of the joint's torque") return "its torque";
  return "the parameter";
}
}  // namespace

Table parameter_sensitivity_table(const fs::path& dir) {
  const TextTable t = read_text_csv(dir / "parameters.csv");
  const ResultFile file(dir / "sensitivity.json");
  const Json& a = file.json.at("amplification");
  Table out{"parameter_sensitivity_" + dir.filename().string(),
            "Which 1 % error moves the step most (" + dir.filename().string() + ")",
            {"rank", "parameter", "per 1 % of", "largest (deg)", "joint", "dth1", "dth2", "dth3",
             "dth4", "dth6"},
            {},
            ""};
  for (const std::vector<std::string>& r : t.rows) {
    if (r[t.column("at")] != "end" || out.rows.size() == 10) continue;
    std::vector<std::string> row{
        r[t.column("rank")], r[t.column("parameter")], per_percent_of(r[t.column("unit")]),
        significant(std::stod(r[t.column("largest_deg_per_percent")]), 3), r[t.column("joint")]};
    for (const char* c : {"dth1_deg_per_percent", "dth2_deg_per_percent", "dth3_deg_per_percent",
                          "dth4_deg_per_percent", "dth6_deg_per_percent"}) {
      row.push_back(significant(std::stod(r[t.column(c)]), 3));
    }
    out.rows.push_back(std::move(row));
  }
  out.note = "The linearised replay's angle change at its end (t = " +
             significant(number(file.json.at("end_s")), 3) +
             " s) per 1 % of each parameter (a torque bias: per 1 % of that joint's RMS torque; a "
             "gain: per 1 % of its torque at each instant), "
             "deg; first order, so it holds while the change stays small (docs/sensitivity.md). "
             "Amplification sigma_1(Phi) = " +
             significant(number(a.at("sigma1_at_end")), 3) + ", Lyapunov exponent " +
             significant(number(a.at("ftle_at_end_per_s")), 3) + " /s. " +
             provenance_text(file.record, "From gaitlab sensitivity");
  return out;
}

Table reproduction_table(const fs::path& dir) {
  const TextTable t = read_text_csv(dir / "reproduction.csv");
  const ResultFile file(dir / "reproduction.json");
  const double paper_tf = file.json.at("paper_tf").get<double>();
  Table out{"reproduction",
            "The paper's 2.3 m/s first step under each reading (paper: tf = " +
                format_double(paper_tf) + " s)",
            {"reading", "tf (s)", "tf - paper (s)", "step length (m)", "J", "T1 (N m @ s)",
             "T2 (N m @ s)", "T3 (N m @ s)", "T4 (N m @ s)", "T6 (N m @ s)", "lowest hip (% leg)",
             "C1 stance > swing", "C2 T1 largest near tf", "C3 T4 smallest", "C4 th1 ~ th2 > half",
             "outside human", "result"},
            {},
            ""};
  const auto cell = [&](const std::vector<std::string>& r, const char* name) -> const std::string& {
    return r[t.column(name)];
  };
  const auto value = [&](const std::vector<std::string>& r, const char* name) {
    return std::stod(cell(r, name));
  };
  const auto yes = [&](const std::vector<std::string>& r, const char* name) {
    return std::string(cell(r, name) == "1" ? "yes" : "no");
  };
  for (const std::vector<std::string>& r : t.rows) {
    std::vector<std::string> row{cell(r, "label"), significant(value(r, "tf")),
                                 significant(value(r, "tf_minus_paper"), 3),
                                 significant(value(r, "step_length")), significant(value(r, "J"))};
    for (int n : kLinkNumber) {
      const std::string T = "T" + std::to_string(n);
      row.push_back(significant(value(r, (T + "_peak").c_str())) + " @ " +
                    significant(value(r, (T + "_peak_t").c_str()), 3));
    }
    row.push_back(significant(100 * value(r, "lowest_hip_fraction"), 3));
    for (const char* c : {"claim_stance_exceeds_swing", "claim_T1_largest_near_tf",
                          "claim_T4_smallest", "claim_straight_stance_knee"}) {
      row.push_back(yes(r, c));
    }
    // Plausibility (older files have no such column).
    row.push_back(t.has_column("outside_human") ? cell(r, "outside_human") : "-");
    std::string result = cell(r, "feasible") == "1" ? "feasible" : "infeasible";
    if (cell(r, "group") != "paper_era" && cell(r, "feasible") == "1") {
      result += (cell(r, "stable") == "1" ? ", stable (" : ", not stable (") + cell(r, "starts") +
                " starts)";
    }
    if (cell(r, "physical") == "1") result += ", physical";
    // The steady step's stability (older files have no such column).
    const auto floquet = std::find(t.columns.begin(), t.columns.end(), "largest_floquet_modulus");
    if (floquet != t.columns.end() &&
        !r[static_cast<std::size_t>(floquet - t.columns.begin())].empty()) {
      result += ", Floquet |mu| " +
                significant(std::stod(r[static_cast<std::size_t>(floquet - t.columns.begin())]), 3);
    }
    row.push_back(result);
    out.rows.push_back(std::move(row));
  }
  const Json& config = file.record.settings.at("reproduction");
  out.note =
      "Peak |T| over the first step and when (s from its start). Claims (docs/reproduction.md): "
      "C1 int(T1^2+T2^2+T6^2) > int(T3^2+T4^2); C2 T1 has the largest peak, at t >= 0.9 tf; "
      "C3 T4 the smallest peak; C4 |th2 - th1| < 1 deg on more than half the step. Outside "
      "human: how many plausibility items (reproduction.csv, docs/optimizer.md) lie outside the "
      "gait literature's ranges. "
      "Stable: the best of the first half of the starts equals the best of all (starts "
      "doubled from " +
      std::to_string(config.at("starts").get<int>()) + " until so, at most " +
      std::to_string(config.at("max_starts").get<int>()) + "). " +
      "Physical: the hip at or above " +
      significant(100 * config.at("min_hip_fraction").get<double>(), 3) +
      " % of the leg and every step at least " +
      significant(100 * config.at("min_step_fraction").get<double>(), 3) + " % of it long. " +
      provenance_text(file.record, "From gaitlab reproduce");
  return out;
}

Table feedback_window_table(const fs::path& dir) {
  const TextTable w = read_text_csv(dir / "window.csv");
  const ResultFile file(dir / "scan.json");
  const Json& scan = file.json.at("record").at("settings").at("scan");
  const std::string stem = dir.filename().string();
  Table out{"feedback_window_" + stem,
            "How much feedback the direct approach needs (" + stem + ")",
            {"perturbation", "level", "delay (ms)", "least omega (rad/s)", "fails at",
             "greatest omega (rad/s)", "fails again at", "undecided omegas", "feedback share",
             "floor (deg)"},
            {},
            ""};
  const auto cell = [&](const std::vector<std::string>& r, const char* c) {
    const std::string& v = r[w.column(c)];
    return v.empty() ? std::string("-") : significant(std::stod(v), 3);
  };
  // Files from before the scan measured its floor have no such column.
  const auto floor_cell = [&](const std::vector<std::string>& r) {
    return w.has_column("floor_deg") ? cell(r, "floor_deg") + " at " + cell(r, "floor_omega")
                                     : std::string("-");
  };
  for (const auto& r : w.rows) {
    std::string undecided = "-";
    if (!r[w.column("uncertain_low")].empty()) {
      undecided = cell(r, "uncertain_low") + " .. " + cell(r, "uncertain_high");
    }
    out.rows.push_back(
        {r[w.column("arm")], r[w.column("level")],
         significant(1000 * std::stod(r[w.column("delay_s")]), 3),
         r[w.column("least_omega")].empty() ? "none in the grid" : cell(r, "least_omega"),
         cell(r, "least_bracket"), cell(r, "greatest_omega"), cell(r, "greatest_bracket"),
         undecided, cell(r, "share_at_least"), floor_cell(r)});
  }
  const Json& f = scan.at("feedback");
  out.note =
      "Closed loop: " + f.at("law").get<std::string>() + ", zeta " +
      significant(f.at("zeta").get<double>(), 3) +
      " around the open-loop perturbation of each row. A trial fails on " +
      scan.at("failure").get<std::string>() +
      "; the window is the omega range whose "
      "Monte Carlo failure rate is at most " +
      significant(scan.at("target_rate").get<double>(), 3) + ", its edges found by " +
      std::to_string(scan.at("bisection_steps").get<int>()) +
      " bisection steps in ln omega between the grid's points (fails at: the bracket's "
      "other end). Undecided: the omegas whose 95 % Wilson interval of the rate holds the "
      "target. Feedback share: the median RMS of the feedback torque over the plan's, at "
      "the least omega. Floor: trial 0's worst-joint deviation against the same trial at 1/100 "
      "of the loop's tolerances (deg, a lower bound on its angle error), at the least omega, or "
      "the grid's largest where none holds the step. " +
      std::to_string(file.json.at("record").at("settings").at("study").at("trials").get<int>()) +
      " trials per point on common random numbers. " +
      provenance_text(file.record, "From gaitlab gain-scan");
  return out;
}

namespace {

// Each kind by the file that marks it, in the order of precedence (a
// reproduction directory also holds optimize results, ...).
constexpr std::pair<ResultKind, const char*> kResultFiles[] = {
    {ResultKind::reproduction, "reproduction.csv"},
    {ResultKind::sweep, "sweep.csv"},
    {ResultKind::replay, "replay.json"},
    {ResultKind::study, "study.json"},
    {ResultKind::sensitivity, "sensitivity.json"},
    {ResultKind::gain_scan, "scan.json"},
    {ResultKind::optimize, "summary.json"}};

}  // namespace

ResultKind result_kind(const fs::path& dir) {
  for (const auto& [kind, file] : kResultFiles) {
    if (fs::exists(dir / file)) return kind;
  }
  return ResultKind::unknown;
}

fs::path result_file(const fs::path& dir) {
  for (const auto& [kind, file] : kResultFiles) {
    if (fs::exists(dir / file)) return dir / file;
  }
  return dir;
}

std::vector<Table> tables_for(const std::vector<fs::path>& dirs) {
  std::vector<fs::path> sweeps, optimizations, replays, studies, reproductions, sensitivities,
      scans;
  for (const fs::path& d : dirs) {
    switch (result_kind(d)) {
      case ResultKind::sweep:
        sweeps.push_back(d);
        break;
      case ResultKind::optimize:
        optimizations.push_back(d);
        break;
      case ResultKind::replay:
        replays.push_back(d);
        break;
      case ResultKind::study:
        studies.push_back(d);
        break;
      case ResultKind::reproduction:
        reproductions.push_back(d);
        break;
      case ResultKind::sensitivity:
        sensitivities.push_back(d);
        break;
      case ResultKind::gain_scan:
        scans.push_back(d);
        break;
      case ResultKind::unknown:
        throw FileError(d.string() +
                        ": no sweep.csv, summary.json, replay.json, study.json, "
                        "sensitivity.json, scan.json or reproduction.csv");
    }
  }
  // A table of several directories names the one whose content is wrong.
  const auto each = [](const std::vector<fs::path>& ds, auto&& f) {
    for (const fs::path& d : ds) named_with_file(result_file(d), [&] { f(d); });
  };
  std::vector<Table> out;
  each(sweeps, [&](const fs::path& d) { out.push_back(speed_sweep_table(d)); });
  if (!optimizations.empty()) out.push_back(optimizer_table(optimizations));  // names its files
  if (!replays.empty()) out.push_back(integrator_table(replays));
  each(studies, [&](const fs::path& d) {
    const StudySummary s(d);
    const bool direct = !s.arms_on("direct").empty(), inverse = !s.arms_on("inverse").empty();
    const std::string stem = d.filename().string();
    std::vector<Table> mine;
    if (direct) mine.push_back(direct_sensitivity_table(d));
    if (inverse) mine.push_back(inverse_sensitivity_table(d));
    if (direct && inverse) {
      mine.push_back(paired_table(d));
      add_least_omega_columns(mine.back(), d, scans);
    }
    // Several studies of one kind: tell their tables apart by directory.
    for (Table& t : mine) {
      t.id += "_" + stem;
      t.title += " (" + stem + ")";
      out.push_back(std::move(t));
    }
  });
  each(reproductions, [&](const fs::path& d) { out.push_back(reproduction_table(d)); });
  each(sensitivities, [&](const fs::path& d) { out.push_back(parameter_sensitivity_table(d)); });
  each(scans, [&](const fs::path& d) { out.push_back(feedback_window_table(d)); });
  return out;
}

}  // namespace gaitlab
