#include "report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/json_file.hpp"
#include "io/numeric_csv.hpp"
#include "io/plan_file.hpp"
#include "io/result_record.hpp"
#include "io/text_csv.hpp"
#include "io/trajectory_csv.hpp"
#include "model/ground_reaction.hpp"
#include "model/kinematics.hpp"
#include "model/units.hpp"
#include "report/recorded_settings.hpp"
#include "report/result_tables.hpp"
#include "report/study_summary.hpp"

namespace gaitlab {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = kDegPerRad;

// One size for every figure: readable at a paper's column width when the
// SVG is placed at 3.5 in (fonts 9 pt there) and the PNG at 300 dpi.
std::string terminal(bool png, bool tall) {
  const int height = tall ? 900 : 650;
  return png ? "set terminal pngcairo size 1050," + std::to_string(height) +
                   " enhanced font 'DejaVu Sans,24' linewidth 2"
             : "set terminal svg size 525," + std::to_string(height / 2) +
                   " dynamic enhanced font 'DejaVu Sans,12' linewidth 1";
}

void write_text(const fs::path& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& o) { o << text; });
}

// A gnuplot script that draws `body` once per terminal (PNG, then SVG), or
// as an animated GIF.
Figure make_figure(const fs::path& out, const std::string& id, const std::string& title,
                   const std::string& body, bool animated = false, bool tall = false) {
  Figure f{id, title, out / (id + ".gp"), {}};
  std::ostringstream s;
  s << "# " << title << " (written by gaitlab plot; run: gnuplot " << id << ".gp)\n";
  if (animated) {
    s << "set terminal gif animate delay 5 loop 0 size 800,500 enhanced font 'DejaVu Sans,14'\n"
      << "set output '" << id << ".gif'\n"
      << body;
    f.outputs.push_back(out / (id + ".gif"));
  } else {
    for (const bool png : {true, false}) {
      const std::string ext = png ? "png" : "svg";
      s << "reset session\n"
        << terminal(png, tall) << "\nset output '" << id << '.' << ext << "'\n"
        << body << "\nunset output\n";
      f.outputs.push_back(out / (id + "." + ext));
    }
  }
  write_text(f.script, s.str());
  return f;
}

std::string num(double v) { return format_double(v); }

// A name for enhanced-text labels: underscores would start subscripts.
std::string label(std::string name) {
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

// --- optimize: the paper's Figures 2-4 and an animation --------------------

std::vector<Figure> step_figures(const fs::path& dir, const fs::path& out) {
  const Trajectory plan = read_trajectory_csv(dir / "trajectory.csv");
  const Json summary = read_json_file(dir / "summary.json");
  // The plan and its model as every other command reads them, refused the
  // same way (issue 35, D8: plot drew plans of duration 0 or M1 = 0).
  const ModelParameters p = read_plan_file(dir).model;
  const FiveLinkModel model(p);
  const double tf = plan.back().t;
  const std::string tag = dir.filename().string();
  const std::string speed = format_double(summary.at("step").at("speed").get<double>());

  // The stance foot's reaction (model/ground_reaction.hpp): forces against
  // t, the centre of pressure along the ground, and at each exposure of the
  // stick figure the force drawn from it (0.25 m per body weight).
  const double weight = model.total_mass() * p.g, arrow = 0.25 / weight;
  const FootGeometry foot = stance_foot(p);
  std::ostringstream reaction, pressure, forces;
  std::ostringstream angles, torques, path, stick, frames;
  for (const TrajectorySample& s : plan) {
    const FootLoad load = stance_foot_load(model, link_trig(s.q), s.qd, s.qdd, s.torque(kLink1));
    const double cop = load.force.y() > 0 ? load.centre_of_pressure() : std::nan("");
    reaction << num(s.t) << ' ' << num(load.force.x()) << ' ' << num(load.force.y()) << ' '
             << (std::isnan(cop) ? "NaN" : num(cop)) << '\n';
    if (!std::isnan(cop)) pressure << num(cop) << " 0 " << num(s.t / tf) << '\n';
    angles << num(s.t / tf);
    torques << num(s.t / tf);
    for (Eigen::Index j = 0; j < 5; ++j) {
      angles << ' ' << num(s.q(j) * kDeg);
      torques << ' ' << num(s.torque(j));
    }
    angles << '\n';
    torques << '\n';
    const Landmarks x = landmark_positions(model, s.q);
    path << num(x.swing_ankle.x()) << ' ' << num(x.swing_ankle.y()) << '\n';
  }
  const auto polyline = [&](std::ostringstream& o, const TrajectorySample& s, double colour) {
    const Landmarks x = landmark_positions(model, s.q);
    for (const Vector2& v :
         {x.swing_toe, x.swing_ankle, x.swing_knee, x.hip, x.stance_knee, x.stance_ankle}) {
      o << num(v.x()) << ' ' << num(v.y()) << ' ' << num(colour) << '\n';
    }
  };
  const int exposures = 11;
  for (int k = 0; k < exposures; ++k) {
    const std::size_t i = (plan.size() - 1) * k / (exposures - 1);
    polyline(stick, plan[i], plan[i].t / tf);
    stick << '\n';
    const TrajectorySample& s = plan[i];
    const FootLoad load = stance_foot_load(model, link_trig(s.q), s.qd, s.qdd, s.torque(kLink1));
    if (load.force.y() > 0) {
      forces << num(load.centre_of_pressure()) << " 0 " << num(arrow * load.force.x()) << ' '
             << num(arrow * load.force.y()) << ' ' << num(s.t / tf) << '\n';
    }
  }
  const int frame_count = 61;
  for (int k = 0; k < frame_count; ++k) {
    polyline(frames, plan[(plan.size() - 1) * k / (frame_count - 1)], 0);
    frames << "\n\n";
  }
  const std::string id = "step_" + tag;
  write_text(out / (id + "_angles.dat"), "# t/tf th1 th2 th3 th4 th6 (deg)\n" + angles.str());
  write_text(out / (id + "_torques.dat"), "# t/tf T1 T2 T3 T4 T6 (N m)\n" + torques.str());
  write_text(out / (id + "_path.dat"), "# swing ankle x y (m)\n" + path.str());
  write_text(out / (id + "_stick.dat"),
             "# toe, ankle, knee, hip, knee, ankle (m), t/tf\n" + stick.str());
  write_text(out / (id + "_frames.dat"), "# one stick figure per index\n" + frames.str());
  write_text(out / (id + "_reaction.dat"),
             "# t (s), Fx, Fy (N), centre of pressure x (m from the stance ankle; NaN where "
             "Fy <= 0)\n" +
                 reaction.str());
  write_text(out / (id + "_pressure.dat"),
             "# centre of pressure x, 0 (m), t/tf\n" + pressure.str());
  write_text(out / (id + "_forces.dat"),
             "# ground force at the exposures: from (x_p, 0), (Fx, Fy) at 0.25 m per body "
             "weight, t/tf\n" +
                 forces.str());

  const std::string names[] = {"{/Symbol q}_1 stance shank", "{/Symbol q}_2 stance thigh",
                               "{/Symbol q}_3 swing thigh", "{/Symbol q}_4 swing shank",
                               "{/Symbol q}_6 HAT"};
  const std::string torque_names[] = {"T_1 ankle", "T_2 stance knee", "T_3 swing hip",
                                      "T_4 swing knee", "T_6 stance hip"};
  std::ostringstream fig2, fig4;
  // Labels with spaces go through a gnuplot array (word() would split them).
  const auto labelled_plot = [&](std::ostringstream& o, const std::string& data,
                                 const std::string* labels) {
    o << "array L[5] = [";
    for (int j = 0; j < 5; ++j) o << (j ? ", " : "") << '"' << labels[j] << '"';
    o << "]\nplot for [j=1:5] '" << data << "' u 1:(column(j+1)) w l lw 2 t L[j]\n";
  };
  fig2 << "set title 'Joint angles (" << speed << " m/s, t_f = " << significant(tf, 3)
       << " s)'\nset xlabel 't / t_f'\nset ylabel 'angle (deg)'\nset key below horizontal maxcols "
          "3\nset grid\n";
  labelled_plot(fig2, id + "_angles.dat", names);
  fig4 << "set title 'Joint torques (" << speed << " m/s)'\nset xlabel 't / t_f'\n"
       << "set ylabel 'torque (N m)'\nset key below horizontal maxcols 3\nset grid\n";
  labelled_plot(fig4, id + "_torques.dat", torque_names);

  std::ostringstream fig3;
  fig3 << "set title 'First step, every t_f/10 (HAT not drawn)'\n"
       << "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\n"
       << "set key below horizontal maxcols 2 font ',18'\n"
       << "set cblabel 't / t_f'\nset palette defined (0 '#2166ac', 0.5 '#999999', 1 '#b2182b')\n"
       << "set xrange [-0.3:*]\nset yrange [-0.05:*]\n"
       << "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lw 2 lc rgb 'black'\n"
       << "set arrow 2 from first " << num(-foot.heel) << ", first 0 to first " << num(foot.toe)
       << ", first 0 nohead lw 6 lc rgb '#555555'\n"
       << "plot '" << id << "_stick.dat' u 1:2:3 w l lw 2 lc palette notitle, \\\n"
       << "     '" << id
       << "_path.dat' u 1:2 w l dt 2 lw 2 lc rgb '#1b7837' t 'swing ankle path', \\\n"
       << "     '" << id
       << "_forces.dat' u 1:2:3:4:5 w vectors head filled lw 1.5 lc palette "
          "t 'ground force (0.25 m per body weight)', \\\n"
       << "     '" << id << "_pressure.dat' u 1:2:3 w p pt 7 ps 0.4 lc palette "
       << "t 'centre of pressure'\n";
  // The ground's reaction against t: the forces with body weight marked,
  // the centre of pressure with the sole's ends.
  std::ostringstream grf;
  grf << "set multiplot layout 2,1 title 'Ground reaction on the stance foot (" << speed
      << " m/s, t_f = " << significant(tf, 3) << " s)'\n"
      << "set grid\nset key top left horizontal\nset xrange [0:" << num(tf) << "]\n"
      << "set ylabel 'force (N)'\nunset xlabel\n"
      << "set arrow 1 from graph 0, first " << num(weight) << " to graph 1, first " << num(weight)
      << " nohead dt 2 lc rgb 'black'\n"
      << "set label 1 'body weight " << significant(weight, 3) << " N' at graph 0.02, first "
      << num(weight) << " offset 0,0.6 font ',18'\n"
      << "plot '" << id << "_reaction.dat' u 1:3 w l lw 2 lc rgb '#2166ac' t 'F_y', \\\n"
      << "     '' u 1:2 w l lw 2 lc rgb '#b2182b' t 'F_x'\n"
      << "unset arrow 1\nunset label 1\n"
      << "set xlabel 't (s)'\nset ylabel 'centre of pressure x_p (m)'\nunset key\n"
      << "set label 2 'toe' at graph 0.98, first " << num(foot.toe) << " right offset 0,-0.8 "
      << "font ',18'\nset label 3 'heel' at graph 0.98, first " << num(-foot.heel)
      << " right offset 0,0.6 font ',18'\n"
      << "set arrow 2 from graph 0, first " << num(foot.toe) << " to graph 1, first "
      << num(foot.toe) << " nohead dt 2 lc rgb '#555555'\n"
      << "set arrow 3 from graph 0, first " << num(-foot.heel) << " to graph 1, first "
      << num(-foot.heel) << " nohead dt 2 lc rgb '#555555'\n"
      << "plot '" << id << "_reaction.dat' u 1:4 w l lw 2 lc rgb '#1b7837' notitle\n"
      << "unset multiplot\n";

  std::ostringstream anim;
  anim << "set title 'First step at " << speed
       << " m/s'\nset size ratio -1\nset xrange [-0.4:1.6]\n"
       << "set yrange [-0.05:1.1]\nunset key\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
       << "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lw 2 lc rgb 'black'\n"
       << "do for [i=0:" << frame_count - 1 << "] {\n  plot '" << id
       << "_path.dat' u 1:2 w l dt 2 lc rgb '#1b7837', \\\n"
       << "       '" << id
       << "_frames.dat' index i u 1:2 w lp pt 7 ps 1 lw 4 lc rgb '#2166ac'\n}\n";

  return {
      make_figure(out, id + "_fig2_angles", "Figure 2: joint angles against t/tf", fig2.str()),
      make_figure(out, id + "_fig3_stick", "Figure 3: multiple-exposure stick figure", fig3.str()),
      make_figure(out, id + "_fig4_torques", "Figure 4: joint torques against t/tf", fig4.str()),
      make_figure(out, id + "_reaction", "The stance foot's ground reaction against t", grf.str(),
                  false, true),
      make_figure(out, id + "_animation", "Animation of the step", anim.str(), true)};
}

// --- replay: plan against replay --------------------------------------------

// "sampled torques, erk/fehlberg78 rtol 1e-09": how a replay was made.
std::string integrator_text(const Json& integrator, const Json& input) {
  return input.at("kind").get<std::string>() + " torques, " +
         recorded_integrator_label(integrator) + " rtol " +
         significant(integrator.at("rtol").get<double>(), 1);
}

std::vector<Figure> replay_figures(const fs::path& dir, const fs::path& out) {
  const Json record = read_json_file(dir / "replay.json");
  // The plan as named when the replay ran (relative to where it ran, or to
  // the replay's parent), else the replay's default place (PLAN/replay), so
  // that moved result trees still plot.
  const ResultRecord provenance = read_record(record, (dir / "replay.json").string());
  fs::path named;
  for (const InputFile& f : provenance.inputs) {
    if (f.role == "plan") named = fs::path(f.path).parent_path();
  }
  fs::path plan_dir = dir.parent_path();
  for (const fs::path& candidate : {named, dir.parent_path() / named}) {
    if (fs::exists(candidate / "trajectory.csv")) {
      plan_dir = candidate;
      break;
    }
  }
  const Trajectory plan = read_trajectory_csv(plan_dir / "trajectory.csv");
  const Trajectory replayed = read_trajectory_csv(dir / "replay.csv");
  const std::string id =
      "replay_" + dir.parent_path().filename().string() + "_" + dir.filename().string();
  std::ostringstream p, r;
  for (const TrajectorySample& s : plan) {
    p << num(s.t);
    for (Eigen::Index j = 0; j < 4; ++j) p << ' ' << num(s.q(j) * kDeg);
    p << '\n';
  }
  for (const TrajectorySample& s : replayed) {
    r << num(s.t);
    for (Eigen::Index j = 0; j < 4; ++j) r << ' ' << num(s.q(j) * kDeg);
    r << '\n';
  }
  write_text(out / (id + "_plan.dat"), "# t th1..th4 (deg)\n" + p.str());
  write_text(out / (id + "_replay.dat"), "# t th1..th4 (deg)\n" + r.str());
  const Json& settings = provenance.settings.at("replay");
  const Json& integrator = settings.at("integrator");
  const std::string how = integrator_text(integrator, settings.at("input"));
  std::ostringstream a;
  a << "set title 'Plan (solid), open-loop replay (dashed)'\n"
    << "set label 1 '" << how << "' at graph 0.02, graph 0.06 font ',18'\n"
    << "set xlabel 't (s)'\nset ylabel 'angle (deg)'\nset key outside right top\nset grid\n"
    << "set xrange [0:" << num(plan.back().t) << "]\n"
    << "array L[4] = ['{/Symbol q}_1', '{/Symbol q}_2', '{/Symbol q}_3', '{/Symbol q}_4']\n"
    << "plot for [j=1:4] '" << id << "_plan.dat' u 1:(column(j+1)) w l lw 2 lc j t L[j], \\\n"
    << "     for [j=1:4] '" << id << "_replay.dat' u 1:(column(j+1)) w l lw 2 dt 2 lc j notitle\n";
  const NumericTable deviation = read_numeric_csv(dir / "deviation.csv");
  std::ostringstream dd;
  const std::size_t t_col = *deviation.column_index("t"),
                    d_col = *deviation.column_index("max_dth");
  for (const std::span<const double> row : deviation.rows()) {
    dd << num(row[t_col]) << ' ' << num(std::max(row[d_col], 1e-12)) << '\n';
  }
  write_text(out / (id + "_deviation.dat"),
             "# t (s), largest joint-angle deviation (deg)\n" + dd.str());
  std::ostringstream d;
  d << "set title 'Replay deviation from the plan'\nset xlabel 't (s)'\n"
    << "set ylabel 'deviation (deg)'\nset logscale y\nset format y '10^{%L}'\n"
    << "set yrange [1e-10:1e3]\nset xrange [0:" << num(plan.back().t) << "]\nset grid\n"
    << "set key bottom right font ',18'\n"
    << "set label 1 '" << integrator_text(integrator, settings.at("input"))
    << "' at graph 0.03, graph 0.92 font ',18'\n"
    << "plot '" << id << "_deviation.dat' u 1:2 w l lw 2 t 'largest over joints', \\\n"
    << "     1 w l dt 2 lc rgb 'gray' t '1 deg', 10 w l dt 2 lc rgb 'black' t '10 deg'";
  // Beside the deviation, what the integrator alone gives (docs/direct.md).
  if (record.contains("numerical_floor")) {
    d << ", \\\n     "
      << num(std::max(record["numerical_floor"]["at_settings"]["final_deg"].get<double>(), 1e-12))
      << " w l dt 3 lw 2 lc rgb 'dark-red' t 'numerical floor (exact input)'";
  }
  d << "\n";
  return {make_figure(out, id + "_vs_plan", "Plan against the open-loop replay", a.str()),
          make_figure(out, id + "_deviation", "Replay deviation over time", d.str())};
}

// --- study: bands, rates, errors ---------------------------------------------

// What every figure of one study shares.
struct StudyFigures {
  const StudySummary& s;
  const fs::path& out;
  std::string tag;         // "study_DIR"
  double tf;               // s
  int points;              // output samples of a replay
  std::string level_tics;  // gnuplot: the levels as x tics
  std::vector<Figure> figures;
};

// Deviation bands: at each output time, over the trials still running,
// while at least half of them are; one figure per direct arm.
void deviation_band_figures(StudyFigures& f, const fs::path& dir) {
  const StudySummary& summary = f.s;
  const std::vector<double>& levels = summary.levels;
  const double tf = f.tf;
  const int points = f.points;
  const std::string& tag = f.tag;
  const fs::path& out = f.out;
  const Json& record = summary.record;
  std::vector<Figure>& figures = f.figures;
  const std::vector<std::string> direct = summary.arms_on("direct");
  // Deviation bands: at each output time, over the trials still running,
  // while at least half of them are.
  const TextTable curves = read_text_csv(dir / "deviation_curves.csv");
  const std::size_t arm_col = curves.column("arm"), level_col = curves.column("level_index");
  for (const std::string& arm : direct) {
    std::ostringstream data;
    data << "# t, then per level: median p5 p95 of the largest joint-angle deviation (deg)\n";
    for (int i = 0; i < points; ++i) {
      data << num(tf * i / (points - 1));
      for (std::size_t l = 0; l < levels.size(); ++l) {
        std::vector<double> v;
        std::size_t trials = 0;
        for (const auto& row : curves.rows) {
          if (row[arm_col] != arm || std::stoul(row[level_col]) != l) continue;
          ++trials;
          const std::string& c = row[3 + i];
          if (!c.empty()) v.push_back(std::max(std::stod(c), 1e-12));
        }
        if (trials > 0 && v.size() * 2 >= trials) {
          std::sort(v.begin(), v.end());
          const auto q = [&](double p) {
            const double h = (v.size() - 1) * p;
            const std::size_t lo = static_cast<std::size_t>(h), hi = std::min(lo + 1, v.size() - 1);
            return v[lo] + (h - lo) * (v[hi] - v[lo]);
          };
          data << ' ' << num(q(0.5)) << ' ' << num(q(0.05)) << ' ' << num(q(0.95));
        } else {
          data << " NaN NaN NaN";
        }
      }
      data << '\n';
    }
    const std::string id = tag + "_" + arm + "_deviation_bands";
    write_text(out / (id + ".dat"), data.str());
    std::ostringstream s;
    s << "set title 'Deviation from the plan: " << label(arm) << "'\n"
      << "set xlabel 't (s)'\nset ylabel 'deviation (deg)'\nset logscale y\n"
      << "set format y '10^{%L}'\nset yrange [1e-6:1000]\nset xrange [0:" << num(tf)
      << "]\nset grid\n"
      << "set key outside right top title 'level' box\n"
      << "set label 1 'median, 5-95 % band' at graph 0.45, graph 0.08 font ',18'\n"
      << "set style fill transparent solid 0.2 noborder\nplot ";
    for (std::size_t l = 0; l < levels.size(); ++l) {
      const int c = 2 + 3 * static_cast<int>(l);
      s << (l ? ", \\\n     " : "") << "'" << id << ".dat' u 1:" << c + 1 << ":" << c + 2
        << " w filledcurves lc " << l + 1 << " notitle, '" << id << ".dat' u 1:" << c
        << " w l lw 2 lc " << l + 1 << " t '" << format_double(levels[l]) << "'";
    }
    if (record.contains("floors") && record["floors"].contains("integration")) {
      s << ", \\\n     "
        << num(std::max(record["floors"]["integration"]["at_settings"]["final_deg"].get<double>(),
                        1e-12))
        << " w l dt 3 lw 2 lc rgb 'dark-red' t 'floor'";
    }
    // With linear = on: the linear prediction's median per level, dashed
    // (one gnuplot data block per level).
    if (fs::exists(dir / "linear.csv")) {
      const TextTable linear = read_text_csv(dir / "linear.csv");
      std::ostringstream ld;
      for (std::size_t l = 0; l < levels.size(); ++l) {
        ld << "# level " << format_double(levels[l]) << ": t median p05 p95 (deg)\n";
        for (const auto& row : linear.rows) {
          if (row[linear.column("arm")] != arm ||
              std::stod(row[linear.column("level")]) != levels[l]) {
            continue;
          }
          ld << row[linear.column("t")] << ' '
             << num(std::max(std::stod(row[linear.column("median_deg")]), 1e-12)) << ' '
             << row[linear.column("p05_deg")] << ' ' << row[linear.column("p95_deg")] << '\n';
        }
        ld << "\n\n";
      }
      write_text(out / (id + "_linear.dat"), ld.str());
      for (std::size_t l = 0; l < levels.size(); ++l) {
        s << ", \\\n     '" << id << "_linear.dat' index " << l << " u 1:2 w l dt 2 lw 2 lc "
          << l + 1 << (l == 0 ? " t 'linear (dashed)'" : " notitle");
      }
    }
    s << "\n";
    figures.push_back(make_figure(out, id, "Deviation bands over time", s.str()));
  }
}

// Violation rates and times against level, one figure (two panels) per
// direct arm.
void violation_figures(StudyFigures& f) {
  const StudySummary& summary = f.s;
  const std::vector<double>& levels = summary.levels;
  const std::string& tag = f.tag;
  const fs::path& out = f.out;
  const std::string& level_tics = f.level_tics;
  std::vector<Figure>& figures = f.figures;
  const std::vector<std::string> direct = summary.arms_on("direct");
  // Violation rates and times against level, one panel each.
  for (const std::string& arm : direct) {
    // The posture's violations, the stance foot's (contact events) and the
    // early touchdown, an outcome counted apart.
    const std::vector<std::pair<std::string, std::string>> kinds = {
        {"any_violation", "any"},
        {"ankle_scuff", "ankle scuff"},
        {"stance_knee_hyperextension", "stance knee hyperext."},
        {"swing_knee_hyperextension", "swing knee hyperext."},
        {"trunk_tilt", "trunk tilt"},
        {"fall", "fall"},
        {"heel_rise", "heel rise"},
        {"toe_lift", "toe lift"},
        {"lift_off", "lift-off"},
        {"slip", "slip"},
        {"early_touchdown", "early touchdown (not a violation)"}};
    const std::size_t n = kinds.size();
    std::ostringstream data;
    data << "# level index, then per event: rate low high; then median t > 1 deg, median t to "
            "violation\n";
    bool any_time = false;  // a closed loop may hold every trial within 1 deg
    for (std::size_t l = 0; l < levels.size(); ++l) {
      for (const char* k : {"exceeds_1deg", "any_violation"}) {
        const std::optional<double> v = summary.get(arm, levels[l], k, "median");
        any_time |= v && std::isfinite(*v);
      }
    }
    for (std::size_t l = 0; l < levels.size(); ++l) {
      data << l;
      for (const auto& [k, name] : kinds) {
        data << ' ' << summary.cell(arm, levels[l], k, "rate") << ' '
             << summary.cell(arm, levels[l], k, "rate_low") << ' '
             << summary.cell(arm, levels[l], k, "rate_high");
      }
      data << ' ' << summary.cell(arm, levels[l], "exceeds_1deg", "median") << ' '
           << summary.cell(arm, levels[l], "any_violation", "median") << '\n';
    }
    const std::string id = tag + "_" + arm + "_violations";
    write_text(out / (id + ".dat"), data.str());
    std::ostringstream s;
    s << "set multiplot layout 2,1 title 'Violations: " << label(arm) << "'\n"
      << level_tics
      << "set lmargin at screen 0.17\nset rmargin at screen 0.62\nset key outside right center "
         "font ',17'\n"
      << "unset xlabel\nset ylabel 'rate (95 % CI)'\nset yrange [-0.05:1.05]\nset grid\n"
      << "array K[" << n << "] = [";
    for (std::size_t k = 0; k < n; ++k) s << (k ? ", " : "") << "'" << kinds[k].second << "'";
    s << "]\n"
      // gnuplot's eight colours, then the same dashed: no two series alike.
      << "plot for [k=1:" << std::min<std::size_t>(n, 8) << "] '" << id << ".dat' u ($1 + 0.02*(k-"
      << (n + 1) / 2.0
      << ")):(column(3*k-1)):(column(3*k)):(column(3*k+1)) w yerrorlines lw 2 lc k pt k t K[k], "
      << "for [k=9:" << n << "] '" << id << ".dat' u ($1 + 0.02*(k-" << (n + 1) / 2.0
      << ")):(column(3*k-1)):(column(3*k)):(column(3*k+1)) w yerrorlines lw 2 lc k pt k dt 2 "
      << "t K[k]\n"
      << "set xlabel 'noise level'\nset ylabel 'median t (s)'\n";
    if (any_time) {
      s << "set yrange [0:*]\nplot '" << id << ".dat' u 1:" << 3 * n + 2
        << " w lp lw 2 pt 7 t 'to 1 deg', '' u 1:" << 3 * n + 3
        << " w lp lw 2 pt 5 t 'to first violation'\n";
    } else {
      // No median time at any level (a closed loop may hold every trial within
      // 1 deg), and gnuplot refuses a plot whose every point is undefined: a constant
      // outside the range draws the axes alone.
      s << "set yrange [0:1]\nset label 2 'no median time to report' at "
           "graph 0.5, 0.5 center font ',16'\nplot 2 notitle\nunset label 2\n";
    }
    s << "unset multiplot\n";
    figures.push_back(
        make_figure(out, id, "Violation rate against noise level", s.str(), false, true));
  }
}

// The inverse side's errors against level: the aggregate over the step and
// its interior for every method, then each joint against its own peak.
void inverse_error_figures(StudyFigures& f) {
  const StudySummary& summary = f.s;
  const std::vector<double>& levels = summary.levels;
  const std::string& tag = f.tag;
  const fs::path& out = f.out;
  const std::string& level_tics = f.level_tics;
  std::vector<Figure>& figures = f.figures;
  const std::vector<std::string> inverse = summary.arms_on("inverse");
  if (inverse.empty()) return;
  std::ostringstream data;
  data << "# level index, then per method: median and p95 of the relative RMS torque error "
          "over the step, median over its interior\n";
  for (std::size_t l = 0; l < levels.size(); ++l) {
    data << l;
    for (const std::string& arm : inverse) {
      data << ' ' << summary.cell(arm, levels[l], "relative_rms_error", "median") << ' '
           << summary.cell(arm, levels[l], "relative_rms_error", "p95") << ' '
           << summary.cell(arm, levels[l], "interior_relative_rms_error", "median");
    }
    data << '\n';
  }
  const std::string id = tag + "_inverse_errors";
  write_text(out / (id + ".dat"), data.str());
  std::ostringstream s;
  s << "set title \"Torque error from noisy kinematics\\n{/*0.7 median solid, p95 dashed, "
       "interior (0.1-0.9 tf) dotted}\"\n"
    << level_tics << "set ylabel 'largest joint RMS / plan peak |T|'\nset logscale y\n"
    << "set format y '10^{%L}'\nset grid\n"
    << "set key outside bottom center horizontal maxrows 2 font ',15'\nplot ";
  for (std::size_t a = 0; a < inverse.size(); ++a) {
    const int c = 2 + 3 * static_cast<int>(a);
    s << (a ? ", \\\n     " : "") << "'" << id << ".dat' u 1:" << c << " w lp lw 2 pt 7 lc "
      << a + 1 << " t '" << label(inverse[a]) << "', '' u 1:" << c + 1 << " w l lw 1 dt 2 lc "
      << a + 1 << " notitle, '' u 1:" << c + 2 << " w l lw 2 dt 3 lc " << a + 1 << " notitle";
  }
  s << "\n";
  figures.push_back(make_figure(out, id, "Inverse torque error against noise level", s.str()));
  // Each joint against its own peak |T|, one figure per method.
  for (const std::string& arm : inverse) {
    std::ostringstream joints;
    joints << "# level index, then per joint (T1 T2 T3 T4 T6): median RMS error / that "
              "joint's peak |T|\n";
    for (std::size_t l = 0; l < levels.size(); ++l) {
      joints << l;
      for (const char* j : {"T1", "T2", "T3", "T4", "T6"}) {
        joints << ' '
               << summary.cell(arm, levels[l], std::string("own_relative_rms_error_") + j,
                               "median");
      }
      joints << '\n';
    }
    const std::string joint_id = tag + "_" + arm + "_joint_errors";
    write_text(out / (joint_id + ".dat"), joints.str());
    std::ostringstream g;
    g << "set title 'Torque error per joint: " << label(arm) << "'\n"
      << level_tics << "set ylabel 'RMS error / the joint''s own peak |T|'\nset logscale y\n"
      << "set format y '10^{%L}'\nset grid\nset key outside right top box\n"
      << "array J[5] = ['T1 ankle', 'T2 stance knee', 'T3 swing hip', 'T4 swing knee', "
         "'T6 stance hip']\n"
      << "plot for [j=1:5] '" << joint_id << ".dat' u 1:(column(j+1)) w lp lw 2 pt 7 t J[j]\n";
    figures.push_back(
        make_figure(out, joint_id, "Inverse torque error per joint against noise level", g.str()));
  }
}

// With a closed-loop arm beside open-loop ones: trial 0 of every direct arm
// at the largest level, whose perturbations are the same draw in every arm
// (paired), so the figure shows one noisy trial open and closed loop.
void open_closed_figure(StudyFigures& f, const fs::path& dir) {
  std::map<std::string, std::string> legend;
  bool closed = false, open = false;
  for (const Json& arm : f.s.study().at("arms")) {
    if (arm.at("side") != "direct") continue;
    const std::string name = arm.at("name");
    if (arm.contains("feedback")) {
      closed = true;
      const Json& fb = arm.at("feedback");
      legend[name] = label(fb.at("law").get<std::string>()) + ", omega " +
                     num(fb.at("omega_rad_per_s").get<double>()) + ", delay " +
                     num(1000 * fb.at("delay_s").get<double>()) + " ms";
    } else {
      open = true;
      legend[name] = "open loop";
    }
  }
  if (!closed || !open || f.s.levels.empty()) return;
  const std::size_t level = f.s.levels.size() - 1;
  const TextTable curves = read_text_csv(dir / "deviation_curves.csv");
  const std::string id = f.tag + "_open_closed";
  std::ostringstream plot;
  plot << "set title 'One trial at level " << format_double(f.s.levels[level])
       << ", open and closed loop'\nset xlabel 't (s)'\nset ylabel 'deviation (deg)'\n"
       << "set logscale y\nset format y '10^{%L}'\nset yrange [1e-3:1e3]\nset xrange [0:"
       << num(f.tf) << "]\nset grid\nset key bottom right font ',18'\nplot ";
  int n = 0;
  for (const auto& row : curves.rows) {
    if (std::stoul(row[curves.column("level_index")]) != level ||
        row[curves.column("trial")] != "0") {
      continue;
    }
    const std::string& arm = row[curves.column("arm")];
    std::ostringstream d;
    d << "# t deviation (deg): arm " << arm << ", trial 0\n";
    for (int i = 0; i < f.points; ++i) {
      const std::string& c = row[3 + static_cast<std::size_t>(i)];
      if (c.empty()) break;  // the run ended
      d << num(f.tf * i / (f.points - 1)) << ' ' << num(std::max(std::stod(c), 1e-12)) << '\n';
    }
    const std::string data = id + "_" + std::to_string(n) + ".dat";
    write_text(f.out / data, d.str());
    plot << (n++ ? ", " : "") << "'" << data << "' u 1:2 w l lw 2 t '" << legend[arm] << "'";
  }
  if (n > 0) {
    f.figures.push_back(
        make_figure(f.out, id, "One trial open and closed loop", plot.str() + "\n"));
  }
}

std::vector<Figure> study_figures(const fs::path& dir, const fs::path& out) {
  const StudySummary s(dir);
  std::string level_tics = "set xtics (";
  for (std::size_t l = 0; l < s.levels.size(); ++l) {
    level_tics +=
        (l ? ", " : "") + std::string("'") + format_double(s.levels[l]) + "' " + std::to_string(l);
  }
  level_tics += ")\nset xrange [-0.3:" + std::to_string(s.levels.size() - 0.7) +
                "]\nset xlabel 'noise level'\n";
  StudyFigures f{s,
                 out,
                 "study_" + dir.filename().string(),
                 s.record.at("plan_tf").get<double>(),
                 s.study().at("output_points").get<int>(),
                 level_tics,
                 {}};
  if (!s.arms_on("direct").empty()) {
    deviation_band_figures(f, dir);
    violation_figures(f);
    open_closed_figure(f, dir);
  }
  inverse_error_figures(f);
  return std::move(f.figures);
}

// --- reproduce: what the paper's duration costs ------------------------------

// The study's speed, m/s, from reproduction.json's record.
std::string reproduction_speed(const Json& record, const fs::path& dir) {
  const ResultRecord r = read_record(record, (dir / "reproduction.json").string());
  return format_double(r.settings.at("reproduction").at("speed_m_s").get<double>());
}

// J at each fixed tf, one series per reading, with the free optimum beside it.
std::optional<Figure> cost_vs_fixed_tf_figure(const TextTable& t, const Json& record,
                                              const fs::path& dir, const fs::path& out) {
  const double paper_tf = record.at("paper_tf").get<double>();
  std::map<std::string, std::ostringstream> fixed, free;
  for (const std::vector<std::string>& r : t.rows) {
    const std::string& group = r[t.column("group")];
    if (r[t.column("feasible")] != "1") continue;
    const std::string& variant = r[t.column("variant")];
    const std::string point = r[t.column("tf")] + ' ' + r[t.column("J")] + '\n';
    if (group == "fixed_tf") fixed[variant] << point;
    if (group == "variant") free[variant] << point;
  }
  if (fixed.empty()) return std::nullopt;
  const std::string id = "reproduction_" + dir.filename().string() + "_cost_vs_tf";
  std::ostringstream plot;
  plot << "set title 'Cost against a fixed t_f (" << reproduction_speed(record, dir)
       << " m/s); open circles: free t_f'\nset xlabel 't_f (s)'\nset ylabel 'J (N^2 m s)'\n"
       << "set logscale y\nset grid\nset key bottom left\n"
       << "set arrow 1 from " << num(paper_tf) << ", graph 0 to " << num(paper_tf)
       << ", graph 1 nohead dt 2 lc rgb 'black'\n"
       << "set label 1 'paper' at " << num(paper_tf) << ", graph 0.95 offset 0.5,0\nplot ";
  int k = 0;
  for (auto& [variant, points] : fixed) {
    const std::string data = id + "_" + variant + ".dat";
    write_text(out / data, "# tf (s) J\n" + points.str());
    plot << (k ? ", \\\n     " : "") << "'" << data << "' u 1:2 w lp pt 7 lw 2 lc " << k + 1
         << " t '" << label(variant) << "'";
    if (free.count(variant)) {
      const std::string optimum = id + "_" + variant + "_free.dat";
      write_text(out / optimum, "# tf (s) J\n" + free[variant].str());
      plot << ", '" << optimum << "' u 1:2 w p pt 6 ps 2 lc " << k + 1 << " notitle";
    }
    ++k;
  }
  plot << "\n";
  return make_figure(out, id, "Cost against a fixed tf, the paper's tf marked", plot.str());
}

// One of the reproduction study's one-parameter scans: its group, the
// column holding the scanned value, how it is shown.
struct ScanAxis {
  const char* group;   // "hip_bound"
  const char* column;  // "hip_bound"
  double scale;        // shown value = scale * column
  const char* xlabel;  // gnuplot's
  const char* what;    // "the hip-height bound", in the title
};

// tf and J against a scanned bound, one series per reading; the
// backward-foot optima (step length < 0) are marked apart.
std::optional<Figure> scan_figure(const TextTable& t, const Json& record, const fs::path& dir,
                                  const fs::path& out, const ScanAxis& axis) {
  const double paper_tf = record.at("paper_tf").get<double>();
  std::map<std::string, std::ostringstream> series;
  std::map<std::string, bool> behind;                   // some optimum lands the foot behind
  if (!t.has_column(axis.column)) return std::nullopt;  // a study from before the scan
  for (const std::vector<std::string>& r : t.rows) {
    if (r[t.column("group")] != axis.group || r[t.column("feasible")] != "1") continue;
    behind[r[t.column("variant")]] |= std::stod(r[t.column("step_length")]) < 0;
    series[r[t.column("variant")]] << num(axis.scale * std::stod(r[t.column(axis.column)])) << ' '
                                   << r[t.column("tf")] << ' ' << r[t.column("J")] << ' '
                                   << r[t.column("step_length")] << '\n';
  }
  if (series.empty()) return std::nullopt;
  const std::string id = "reproduction_" + dir.filename().string() + "_" + axis.group;
  std::ostringstream plot;
  plot << "set title 't_f and J against " << axis.what << " (" << reproduction_speed(record, dir)
       << " m/s)'\nset xlabel '" << axis.xlabel << "'\nset ylabel 't_f (s)'\n"
       << "set y2label 'J (N^2 m s)'\nset logscale y2\nset ytics nomirror\nset y2tics\n"
       << "set grid\nset key below\nset yrange [" << num(paper_tf - 0.1)
       << ":*]\nset arrow 1 from graph 0, first " << num(paper_tf) << " to graph 1, first "
       << num(paper_tf) << " nohead dt 2 lc rgb 'black'\n"
       << "set label 1 'paper t_f' at graph 0.02, first " << num(paper_tf)
       << " offset 0,0.7\nplot ";
  int h = 0;
  for (auto& [variant, points] : series) {
    const std::string data = id + "_" + variant + ".dat";
    write_text(out / data,
               std::string("# ") + axis.xlabel + ", tf (s), J, step length (m)\n" + points.str());
    // One reading: plain titles; several: each titled by its reading.
    const std::string who = series.size() > 1 ? ", " + label(variant) : "";
    plot << (h ? ", \\\n     " : "") << "'" << data << "' u 1:2 w lp pt 7 lw 2 lc " << h + 1
         << " t 't_f" << who << "'";
    if (behind[variant]) {
      plot << ", '" << data << "' u 1:($4 < 0 ? $2 : 1/0) w p pt 6 ps 2.5 lc " << h + 1
           << " t 'foot lands behind'";
    }
    plot << ", '" << data << "' u 1:3 axes x1y2 w lp pt 5 dt 3 lc " << h + 1 << " t 'J" << who
         << " (right axis)'";
    ++h;
  }
  plot << "\n";
  return make_figure(out, id, std::string("tf and J against ") + axis.what, plot.str());
}

constexpr ScanAxis kScans[] = {
    {"hip_bound", "hip_bound", 100, "hip bound (% of leg length)", "the hip-height bound"},
    {"torque_limit", "torque_limit", 1, "|T_j| limit, every joint (N m/kg)",
     "a torque limit on every joint"},
    {"foot_height", "foot_height", 1, "swing foot's highest point allowed (m)",
     "the swing foot's height bound"},
    {"friction", "friction", 1, "friction coefficient mu (stance foot on the ground)",
     "the friction the ground supplies"},
    {"foot_length", "foot_scale", 1, "stance foot's sole, times the model's (heel0, L0)",
     "the stance foot's length"},
};

std::vector<Figure> reproduction_figures(const fs::path& dir, const fs::path& out) {
  const TextTable t = read_text_csv(dir / "reproduction.csv");
  const Json record = read_json_file(dir / "reproduction.json");
  std::vector<Figure> figures;
  if (std::optional<Figure> f = cost_vs_fixed_tf_figure(t, record, dir, out))
    figures.push_back(std::move(*f));
  for (const ScanAxis& axis : kScans) {
    if (std::optional<Figure> f = scan_figure(t, record, dir, out, axis))
      figures.push_back(std::move(*f));
  }
  return figures;
}

}  // namespace

// --- sensitivity: the amplification and the parameters that matter -------

std::vector<Figure> sensitivity_figures(const fs::path& dir, const fs::path& out) {
  std::vector<Figure> figures;
  const std::string tag = "sensitivity_" + dir.filename().string();
  const NumericTable sv = read_numeric_csv(dir / "singular_values.csv");
  std::ostringstream d;
  d << "# t sigma1 ftle_per_s\n";
  for (const std::span<const double> row : sv.rows()) {
    if (row[0] <= 0) continue;
    d << num(row[0]) << ' ' << num(row[1]) << ' ' << num(row[11]) << '\n';
  }
  write_text(out / (tag + "_lyapunov.dat"), d.str());
  std::ostringstream g;
  g << "set title 'Amplification along the replay'\nset xlabel 't (s)'\n"
    << "set ylabel 'sigma_1 of Phi(t, 0)'\nset logscale y\nset format y '10^{%L}'\n"
    << "set y2label 'Lyapunov exponent ln(sigma_1) / t (1/s)'\nset y2tics\nset ytics nomirror\n"
    << "set grid\nset key left top\n"
    << "plot '" << tag << "_lyapunov.dat' u 1:2 w l lw 2 t 'sigma_1', '" << tag
    << "_lyapunov.dat' u 1:3 axes x1y2 w l lw 2 dt 2 t 'lambda(t)'\n";
  figures.push_back(
      make_figure(out, tag + "_lyapunov", "Amplification and Lyapunov exponent", g.str()));

  const TextTable p = read_text_csv(dir / "parameters.csv");
  std::ostringstream b;
  b << "# rank parameter largest_deg_per_percent (at the end)\n";
  int n = 0;
  for (const auto& row : p.rows) {
    if (row[p.column("at")] != "end" || n == 15) continue;
    const double v = std::stod(row[p.column("largest_deg_per_percent")]);
    if (v <= 0) continue;
    b << n++ << " \"" << label(row[p.column("parameter")]) << "\" " << num(v) << '\n';
  }
  write_text(out / (tag + "_parameters.dat"), b.str());
  std::ostringstream h;
  h << "set title 'Angle change at the end per 1 % error (first order)'\n"
    << "set ylabel 'largest joint-angle change (deg)'\nset logscale y\nset format y '10^{%L}'\n"
    << "set style fill solid 0.6\nset boxwidth 0.7\nset xtics rotate by -45\nset grid y\n"
    << "plot '" << tag << "_parameters.dat' u 1:3:xtic(2) w boxes lc rgb 'steelblue' notitle\n";
  figures.push_back(
      make_figure(out, tag + "_parameters", "Ranked parameter sensitivities", h.str()));
  return figures;
}

// A gain scan: per arm and level, the violation rate against omega with its
// 95 % interval, one curve per delay; per arm, the least omega against the
// level, one curve per delay.
std::vector<Figure> gain_scan_figures(const fs::path& dir, const fs::path& out) {
  std::vector<Figure> figures;
  const std::string tag = "gain_scan_" + dir.filename().string();
  const TextTable scan = read_text_csv(dir / "scan.csv");
  const TextTable window = read_text_csv(dir / "window.csv");
  const double target =
      read_json_file(dir / "scan.json").at("record").at("settings").at("scan").at("target_rate");
  std::vector<std::string> arms, levels, delays;
  const auto add = [](std::vector<std::string>& v, const std::string& x) {
    if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
  };
  for (const auto& r : scan.rows) {
    add(arms, r[scan.column("arm")]);
    add(levels, r[scan.column("level")]);
    add(delays, r[scan.column("delay_s")]);
  }
  for (const std::string& arm : arms) {
    for (const std::string& level : levels) {
      const std::string id = tag + "_" + arm + "_" + level;
      std::ostringstream plot;
      plot << "set title '" << label(arm) << ", level " << level << ": closed-loop failures'\n"
           << "set xlabel 'omega (rad/s)'\nset ylabel 'failure rate'\nset logscale x\n"
           << "set yrange [0:1.05]\nset grid\nset key left bottom\n"
           << "set arrow from graph 0, first " << num(target) << " to graph 1, first "
           << num(target) << " nohead dt 3\nplot ";
      for (std::size_t k = 0; k < delays.size(); ++k) {
        std::ostringstream d;
        d << "# omega rate rate_low rate_high (delay " << delays[k] << " s)\n";
        for (const auto& r : scan.rows) {
          if (r[scan.column("arm")] != arm || r[scan.column("level")] != level ||
              r[scan.column("delay_s")] != delays[k]) {
            continue;
          }
          d << r[scan.column("omega_rad_per_s")] << ' ' << r[scan.column("rate")] << ' '
            << r[scan.column("rate_low")] << ' ' << r[scan.column("rate_high")] << '\n';
        }
        const std::string data = id + "_d" + std::to_string(k) + ".dat";
        write_text(out / data, d.str());
        const double ms = 1000 * std::stod(delays[k]);
        plot << (k ? ", " : "") << "'" << data << "' u 1:2:3:4 w yerrorlines lw 2 t 'delay "
             << num(ms) << " ms'";
      }
      figures.push_back(make_figure(
          out, id, "Failure rate against omega: " + arm + ", level " + level, plot.str() + "\n"));
    }
    // window.csv's `column` against the level, a curve per delay; none
    // when no row has it (no omega of the grid held the step).
    const auto against_level = [&](const std::string& id, const char* column,
                                   const std::string& title, const std::string& ylabel,
                                   const std::string& caption) {
      std::ostringstream plot;
      plot << "set title '" << label(arm) << ": " << title << "'\n"
           << "set xlabel 'noise level'\nset ylabel '" << ylabel << "'\nset logscale xy\n"
           << "set grid\nset key left top\nplot ";
      int curves = 0;
      for (std::size_t k = 0; k < delays.size(); ++k) {
        std::ostringstream d;
        d << "# level " << column << " (delay " << delays[k] << " s)\n";
        int rows = 0;
        for (const auto& r : window.rows) {
          if (r[window.column("arm")] != arm || r[window.column("delay_s")] != delays[k] ||
              r[window.column(column)].empty()) {
            continue;
          }
          d << r[window.column("level")] << ' ' << r[window.column(column)] << '\n';
          ++rows;
        }
        if (rows == 0) continue;
        const std::string data = id + "_d" + std::to_string(k) + ".dat";
        write_text(out / data, d.str());
        plot << (curves++ ? ", " : "") << "'" << data << "' u 1:2 w lp lw 2 pt 7 t 'delay "
             << num(1000 * std::stod(delays[k])) << " ms'";
      }
      if (curves > 0) figures.push_back(make_figure(out, id, caption + arm, plot.str() + "\n"));
    };
    against_level(tag + "_" + arm + "_least_omega", "least_omega",
                  "the least omega that holds the step", "least omega (rad/s)",
                  "Least omega against the level: ");
    against_level(tag + "_" + arm + "_feedback_share", "share_at_least",
                  "the feedback torque at the least omega", "RMS feedback / RMS plan torque",
                  "Feedback share against the level: ");
  }
  return figures;
}

std::vector<Figure> write_figures(const std::vector<fs::path>& dirs, const fs::path& out) {
  std::vector<Figure> all;
  for (const fs::path& d : dirs) {
    std::vector<Figure> mine;
    switch (result_kind(d)) {
      case ResultKind::sweep:
        throw FileError(d.string() + ": a speed sweep has no figures (gaitlab tables " +
                        d.string() + " gives its table)");
      case ResultKind::unknown:
        throw FileError(d.string() +
                        ": no summary.json, replay.json, study.json, sensitivity.json, "
                        "scan.json or reproduction.csv to plot");
      default:
        break;
    }
    // A wrong file's content named with the file that marks the directory.
    named_with_file(result_file(d), [&] {
      switch (result_kind(d)) {
        case ResultKind::optimize:
          mine = step_figures(d, out);
          break;
        case ResultKind::replay:
          mine = replay_figures(d, out);
          break;
        case ResultKind::study:
          mine = study_figures(d, out);
          break;
        case ResultKind::reproduction:
          mine = reproduction_figures(d, out);
          break;
        case ResultKind::sensitivity:
          mine = sensitivity_figures(d, out);
          break;
        case ResultKind::gain_scan:
          mine = gain_scan_figures(d, out);
          break;
        case ResultKind::sweep:
        case ResultKind::unknown:
          break;  // refused above
      }
    });
    all.insert(all.end(), mine.begin(), mine.end());
  }
  return all;
}

bool gnuplot_available() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

bool draw(const Figure& f) {
  const fs::path dir = f.script.parent_path();
  const std::string command = "cd '" + dir.string() + "' && gnuplot '" +
                              f.script.filename().string() + "' > '" + f.id +
                              ".log' 2>&1 < /dev/null";
  if (std::system(command.c_str()) != 0) return false;
  for (const fs::path& p : f.outputs) {
    if (!fs::exists(p) || fs::file_size(p) == 0) return false;
  }
  fs::remove(dir / (f.id + ".log"));
  return true;
}

}  // namespace gaitlab
