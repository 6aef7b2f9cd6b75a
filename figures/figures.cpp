// The paper's figures and tables (figures.hpp).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "figures/figures.hpp"

#include "analysis/ensemble.hpp"
#include "analysis/paper.hpp"
#include "analysis/profile.hpp"
#include "analysis/readers.hpp"
#include "analysis/report.hpp"
#include "dem/common/error.hpp"
#include "dem/common/format.hpp"
#include "dem/contact/material.hpp"
#include "dem/io/atomic_file.hpp"
#include "workflow/costs.hpp"
#include "workflow/gnuplot.hpp"
#include "workflow/sweep.hpp"
#include "workflow/sweep_runner.hpp"

namespace adem::figures {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The paper's numbers: analysis/paper.hpp.
namespace paper = analysis::paper;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string fmt_g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// What every figure's φ and Z are (docs/reproduction.md, "The protocol" and "Which reading of the slab"): a figure's
// caption line.
std::string caption() {
  return std::string("φ, Z: the ") + analysis::to_string(analysis::figure_reading) +
         " reading of the slab 0.3h–0.8h; stream release below Ad = " + fmt_g(workflow::paper_stream_below_ad) +
         ", sequential above";
}

// Ad = ω / (2 ρ_p U0² R), R = r_p / 2 (docs/physics.md), of a case's resolved scene.
double case_ad(const workflow::SweepCase& c) {
  const auto& s = c.config;
  return analysis::adhesion_parameter(s.material.work_of_adhesion, s.particle.density, s.deposition.velocity,
                                      s.particle.radius);
}

struct Context {
  fs::path out;
  fs::path plans;
  bool quick = false;
  int jobs = 1;
  double min_ad = 0.0;  // cases with Ad below this are left out (0: none)
  workflow::PlanSettings settings;  // --profile, --set
  workflow::Profile profile;        // the figures' profile (the plans folder's paper-profile.toml, or --profile)
  std::map<std::string, std::pair<workflow::SweepPlan, fs::path>> ran;  // plan name → (plan, its run folder)
  std::map<std::string, std::vector<std::string>> plan_notes;  // plan name → what --min-ad left out, the ΔU check
  workflow::CostRecord costs;  // the recorded costs of cases (PLANS/costs.json), for the estimate before each plan
  std::set<std::string> used;                                  // the plans the current figure asked for
  std::vector<std::string> notes;                              // the current figure's other notes (gnuplot failures)

  std::vector<std::string> allowed;  // the plans the current figure declares

  fs::path plan_dir(const std::string& name) const { return out / "runs" / (quick ? name + "-quick" : name); }

  // A plan as the figures run it: its cases above --min-ad (and how many it had).
  std::pair<workflow::SweepPlan, std::size_t> load(const std::string& name) const {
    workflow::SweepPlan p = workflow::load_plan(plans / (name + ".toml"), quick, settings);
    const std::size_t planned = p.cases.size();
    std::erase_if(p.cases, [&](const workflow::SweepCase& c) { return case_ad(c) < min_ad; });
    return {std::move(p), planned};
  }

  // Lowest Ad first: the cost of a deposition grows steeply as Ad falls (docs/reproduction.md), and starting
  // the longest runs first keeps the cores busy to the end (measured on the 38 cases of the φ(U0, ω) grid above
  // Ad = 0.3 on two cores: the wall time was half the summed run times in this order, 1.11 times that in plan
  // order). The packings do not depend on the order: each case is its own process with its own seed.
  static std::vector<const workflow::SweepCase*> run_order(const workflow::SweepPlan& p) {
    std::vector<const workflow::SweepCase*> all;
    for (const auto& c : p.cases) all.push_back(&c);
    std::stable_sort(all.begin(), all.end(), [](const workflow::SweepCase* a, const workflow::SweepCase* b) {
      return case_ad(*a) < case_ad(*b);
    });
    return all;
  }

  // Runs (or reuses) a plan and returns it with its folder.
  const std::pair<workflow::SweepPlan, fs::path>& plan(const std::string& name) {
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      throw std::logic_error("figure asks for plan " + name + ", which its entry in the figure table does not list");
    used.insert(name);
    if (auto it = ran.find(name); it != ran.end()) return it->second;
    auto [p, planned] = load(name);
    const fs::path dir = plan_dir(name);
    const std::vector<const workflow::SweepCase*> all = run_order(p);
    const workflow::CaseRun r = workflow::run_cases(p, all, dir, jobs, "  ", true, &costs);
    // The costs of this folder's finished cases, for a later estimate (docs/sweeps.md, "Estimates").
    workflow::record_finished(p, dir, dir / "costs.json");
    if (!r.failed.empty())
      throw std::runtime_error("plan " + name + ": " + std::to_string(r.failed.size()) + " case(s) failed (logs in " +
                               dir.string() + "/cases/*/deposit.log)");
    if (!r.not_at_rest.empty()) {  // results, but not packings: left out of every figure (rows_of)
      std::string list;
      for (int i : r.not_at_rest) list += " " + workflow::case_folder(i);
      plan_notes[name].push_back("plan " + name + ": " + std::to_string(r.not_at_rest.size()) +
                                 " case(s) not at rest at run.max_time, left out of the figures:" + list);
    }
    if (p.cases.size() == planned) {
      workflow::write_summary(p, dir);
    } else {
      plan_notes[name].push_back("plan " + name + ": " + std::to_string(planned - p.cases.size()) + " of " +
                                 std::to_string(planned) + " cases below Ad = " + fmt_g(min_ad) +
                                 " left out (--min-ad); its figures are partial");
    }
    // The paper keeps the gravity velocity increment ΔU of the fall below 4 % (Sec. 2.2); at H = 4 L the large,
    // slow releases exceed it (r_p = 50 µm at U0 = 0.5 m/s: 14.6 %), so their impacts are faster than U0 and their
    // Ad is nominal. Said, not changed (docs/deposition.md).
    std::size_t over = 0;
    double worst = 0.0;
    std::string which;
    for (const auto& c : p.cases) {
      const double du = scene::gravity_velocity_increment(c.config.deposition);
      if (du > scene::paper_velocity_increment_max) {
        if (++over <= 8) which += " " + workflow::case_folder(c.index) + (c.label.empty() ? "" : " (" + c.label + ")");
      }
      worst = std::max(worst, du);
    }
    if (over > 0) {
      char pct[16];
      std::snprintf(pct, sizeof pct, "%.1f", 100.0 * worst);
      plan_notes[name].push_back("plan " + name + ": " + std::to_string(over) + " of " +
                                 std::to_string(p.cases.size()) +
                                 " cases fall with a gravity velocity increment dU above the paper's 4 % (up to " +
                                 pct + " %; their impacts are faster than U0):" + which +
                                 (over > 8 ? " and " + std::to_string(over - 8) + " more" : ""));
    }
    return ran.emplace(name, std::make_pair(std::move(p), dir)).first->second;
  }
};

// φ and Z of a merged row by the figures' reading (analysis::figure_reading).
double phi_of(const json& r) { return analysis::figure_volume_fraction(r); }
double z_of(const json& r) { return analysis::figure_coordination(r); }

// The finished cases that came to rest (a case stopped at run.max_time is not a packing).
json rows_of(const std::pair<workflow::SweepPlan, fs::path>& pr) {
  json rows = workflow::merge_rows(pr.first, pr.second, nullptr);
  json out = json::array();
  for (auto& r : rows)
    if (r.value("converged", true)) out.push_back(std::move(r));
  return out;
}

// The plan case of a merged row (by its plan index: with --min-ad the plan holds only a subset of its cases).
const workflow::SweepCase& case_of(const std::pair<workflow::SweepPlan, fs::path>& pr, const json& row) {
  const int index = row["index"].get<int>();
  const auto it = std::find_if(pr.first.cases.begin(), pr.first.cases.end(),
                               [&](const workflow::SweepCase& k) { return k.index == index; });
  if (it == pr.first.cases.end()) throw std::runtime_error(pr.first.name + ": no case " + std::to_string(index));
  return *it;
}

// A case by its parameters, as a legend or title names it: "r_p = 1 µm, U0 = 0.5 m/s, ω = 30 mJ/m², Ad = 48".
std::string case_parameters(const workflow::SweepCase& c) {
  const auto& k = c.config;
  return "r_p = " + fmt_g(k.particle.radius * 1e6) + " µm, U0 = " + fmt_g(k.deposition.velocity) +
         " m/s, ω = " + fmt_g(k.material.work_of_adhesion * 1e3) + " mJ/m², Ad = " + fmt_g(case_ad(c));
}

// A data file as the figure's script names it: relative to the script's folder (the figure's), where it runs.
std::string local(const fs::path& p) { return p.filename().string(); }

const char* png_head =
    "set terminal pngcairo size 1000,760 font \",11\"\nset output outfile\nset datafile separator \",\"\n";

void plot(Context& cx, const fs::path& png, const std::string& body) {
  if (!workflow::run_gnuplot(png, png_head + body)) cx.notes.push_back("gnuplot missing or failed: " + png.string());
}

analysis::PackingAnalysis analyse_case(const fs::path& run_dir, const json& row) {
  const auto loaded = analysis::read_packing(run_dir / row["dir"].get<std::string>() / "packing.h5");
  analysis::AnalysisOptions o;
  o.reading = analysis::figure_reading;
  return analysis::analyze(loaded.packing, o);
}

struct MeanSd {
  double mean = 0.0, sd = 0.0;
  std::size_t n = 0;
};
MeanSd mean_sd(const std::vector<double>& x) {
  MeanSd m;
  m.n = x.size();
  if (x.empty()) return m;
  for (double v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  if (x.size() > 1) {
    for (double v : x) m.sd += (v - m.mean) * (v - m.mean);
    m.sd = std::sqrt(m.sd / static_cast<double>(x.size() - 1));
  }
  return m;
}

// Fixed ("%.3f"-like, digits after the point) and general ("%.3g"-like) number text.
std::string fmt(const char* f, double v) {
  const int digits = std::clamp(f[2] - '0', 0, 9);
  char b[64];
  if (f[3] == 'f') {
    std::snprintf(b, sizeof b, "%.*f", digits, v);
  } else {
    std::snprintf(b, sizeof b, "%.*g", digits, v);
  }
  return b;
}

// "mean ± sd" over the seeds (the ± only with several seeds).
std::string plus_minus(const MeanSd& m, const char* f) {
  return fmt(f, m.mean) + (m.n > 1 ? " ± " + fmt(f, m.sd) : "");
}

// ---------------------------------------------------------------------------------------------------------------
// Fig. 1: structures and contact networks, coloured by Z. Points + contact segments (ParaView: packing.xdmf).
void fig_structure(Context& cx, const fs::path& dir) {
  const auto& pr = cx.plan("structure");
  const json rows = rows_of(pr);
  std::ostringstream gp;
  gp << "set multiplot layout 2,2 title 'Packings (first seed): particle centres and contact segments, coloured by "
        "their coordination number Z' font ',12'\nset view 70,30\nset xyplane at 0\nunset key\nset cblabel 'Z'\n"
        "set xlabel 'x [µm]'\nset ylabel 'y [µm]'\nset zlabel 'z [µm]' rotate parallel\n"
        "set palette defined (0 'grey', 1 'blue', 2 'cyan', 3 'green', 4 'orange', 6 'red')\nset cbrange [0:6]\n";
  std::set<std::string> seen;
  for (const auto& r : rows) {
    const std::string label = r["label"].get<std::string>();
    if (!seen.insert(label).second) continue;  // first seed only
    const auto loaded = analysis::read_packing(pr.second / r["dir"].get<std::string>() / "packing.h5");
    const auto& p = loaded.packing;
    const auto co = analysis::coordination(p);
    std::ostringstream pts, net;
    pts << "x_um,y_um,z_um,r_um,Z\n";
    for (std::size_t i = 0; i < p.size(); ++i)
      pts << p.position[i].x() * 1e6 << ',' << p.position[i].y() * 1e6 << ',' << p.position[i].z() * 1e6 << ','
          << p.radius[i] * 1e6 << ',' << co.per_particle[i] << '\n';
    net << "x_um,y_um,z_um,dx_um,dy_um,dz_um,Z\n";
    for (const auto& [i, j] : analysis::geometric_contacts(p)) {
      const Vec3 d = analysis::separation(p, i, j);
      net << p.position[i].x() * 1e6 << ',' << p.position[i].y() * 1e6 << ',' << p.position[i].z() * 1e6 << ','
          << d.x() * 1e6 << ',' << d.y() * 1e6 << ',' << d.z() * 1e6 << ',' << co.per_particle[i] << '\n';
    }
    const fs::path pcsv = dir / ("structure_" + label + ".csv"), ncsv = dir / ("network_" + label + ".csv");
    io::write_text_atomically(pcsv, pts.str());
    io::write_text_atomically(ncsv, net.str());
    gp << "set title \"(" << label << ") " << case_parameters(case_of(pr, r)) << "\\nφ = " << fmt("%.3f", phi_of(r))
       << ", Z = " << fmt("%.2f", z_of(r)) << "\" font ',10'\n"
       << "splot '" << local(pcsv) << "' every ::1 using 1:2:3:5 with points pt 7 ps 0.5 lc palette, '" << local(ncsv)
       << "' every ::1 using 1:2:3:4:5:6:7 with vectors nohead lw 0.6 lc palette\n";
  }
  gp << "unset multiplot\n";
  plot(cx, dir / "structure.png", gp.str());
}

// Fig. 2: φ(U0, ω) for the four sizes.
void fig_phi_u_omega(Context& cx, const fs::path& dir) {
  const auto& pr = cx.plan("phi-u-omega");
  const json rows = rows_of(pr);
  // One row per run, grouped by (r_p, ω) and sorted by U0 within a group: gnuplot then draws each ω as one
  // unbroken line (rows of other groups between two points would break it).
  struct Row {
    const workflow::SweepCase* c;
    const json* r;
  };
  std::vector<Row> sorted;
  for (const auto& r : rows) sorted.push_back({&case_of(pr, r), &r});
  const auto key = [](const Row& x) {
    const auto& k = x.c->config;
    return std::make_tuple(k.particle.radius, -k.material.work_of_adhesion, k.deposition.velocity, x.c->seed);
  };
  std::stable_sort(sorted.begin(), sorted.end(), [&](const Row& a, const Row& b) { return key(a) < key(b); });
  std::ostringstream csv;
  csv << "radius_um,velocity_m_s,work_of_adhesion_mJ_m2,seed,adhesion_parameter,volume_fraction,coordination_number\n";
  for (const auto& [cp, rp] : sorted) {
    const auto& c = *cp;
    const json& r = *rp;
    csv << c.config.particle.radius * 1e6 << ',' << c.config.deposition.velocity << ','
        << c.config.material.work_of_adhesion * 1e3 << ',' << c.seed << ',' << r["adhesion_parameter"].get<double>()
        << ',' << phi_of(r) << ',' << z_of(r) << '\n';
  }
  const fs::path f = dir / "phi_u_omega.csv";
  io::write_text_atomically(f, csv.str());
  // The sizes and works of adhesion the data hold (the quick plan has fewer than the paper's), one panel per size.
  std::set<double> sizes;
  std::set<double, std::greater<>> works;
  for (const auto& row : sorted) {
    sizes.insert(row.c->config.particle.radius * 1e6);
    works.insert(row.c->config.material.work_of_adhesion * 1e3);
  }
  std::ostringstream gp;
  // The key in a band above the data (φ ≤ φ_RCP ≈ 0.64), so that it hides no point; each ω a line in U0
  // (`smooth unique`: sorted by U0, the seeds of one speed averaged).
  gp << "set multiplot layout 2,2 title \"Fig. 2: φ(U0, ω) per particle size; " << caption() << "\" font ',10'\n"
     << "set logscale x\nset xlabel 'U0 [m/s]'\nset ylabel 'φ'\nset yrange [0:0.9]\n"
        "set ytics 0, 0.1, 0.7\nset xrange [0.3:15]\n"
        "set key inside left top horizontal maxcols 2 samplen 2 font ',8'\n";
  for (double rp : sizes) {
    gp << "set title 'r_p = " << fmt_g(rp) << " µm'\nplot ";
    bool first = true;
    for (double w : works) {
      gp << (first ? "" : ", ") << "'" << local(f) << "' every ::1 using (abs($1 - " << rp << ") < 1e-9 && abs($3 - "
         << w << ") < 1e-9 ? $2 : NaN):6 smooth unique with linespoints title 'ω = " << fmt_g(w) << " mJ/m²'";
      first = false;
    }
    if (rp == 1.0)
      gp << ", '-' using 1:2 with points pt 6 ps 2 lc 'black' title 'paper (10 m/s, 30 mJ/m²)'\n10,0.582\ne\n";
    gp << "\n";
  }
  gp << "unset multiplot\n";
  plot(cx, dir / "phi_u_omega.png", gp.str());
}

// All (Ad, φ, Z) points of the ensemble: the φ(U0, ω) grid and the strong-adhesion runs.
std::vector<analysis::EnsembleRun> ensemble(Context& cx) {
  std::vector<analysis::EnsembleRun> runs;
  for (const char* name : {"phi-u-omega", "high-ad"})
    for (const auto& r : rows_of(cx.plan(name)))
      runs.push_back({std::string(name) + "/" + r["dir"].get<std::string>(), r["adhesion_parameter"].get<double>(),
                      phi_of(r), z_of(r)});
  return runs;
}

// Fig. 3: φ(Ad) with the fit φ_RCP - φ = α Ad^λ (paper: α = 0.134 ± 0.005, λ = 0.513 ± 0.016).
void fig_phi_ad(Context& cx, const fs::path& dir) {
  const auto runs = ensemble(cx);
  const auto fit = analysis::fit_volume_fraction(runs);
  io::write_text_atomically(dir / "phi_ad.csv", analysis::ensemble_csv(runs));
  json j = analysis::to_json(fit);
  j["paper"] = {{"alpha", paper::alpha},
                {"alpha_error", paper::alpha_error},
                {"lambda", paper::lambda},
                {"lambda_error", paper::lambda_error}};
  io::write_text_atomically(dir / "phi_ad_fit.json", j.dump(2) + "\n");
  std::ostringstream gp;
  gp << "set title \"Fig. 3: φ(Ad) with the fit φ_{RCP} - φ = α Ad^{λ}\\n"
     << caption() << "\" font ',10'\n"
     << "set logscale x\nset format x '10^{%L}'\nset xlabel 'Ad = ω / (2 ρ_p U0² R)'\nset ylabel 'φ'\nset yrange [0:0.7]\nset key right top\n"
     << "plot '" << local(dir / "phi_ad.csv") << "' every ::1 using 2:3 with points pt 6 title 'adem', (x <= 20 ? "
     << paper::phi_rcp << " - " << paper::alpha << " * x**" << paper::lambda
     << " : NaN) title 'paper fit 0.64 - 0.134 Ad^{0.513} (Ad ≤ 20)' lw 2 dt 2 lc 'red'";
  if (fit.ok)
    gp << ", (x <= 20 ? " << fit.phi_rcp << " - " << fit.alpha << " * x**" << fit.lambda
       << " : NaN) title 'adem fit α = " << fmt("%.3f", fit.alpha) << ", λ = " << fmt("%.3f", fit.lambda)
       << "' lw 2 lc 'blue'";
  gp << ", 0.125 title \"the paper's asymptotic limit φ = 1/2^3 (Ad > 20)\" dt 3 lc 'black'\n";
  plot(cx, dir / "phi_ad.png", gp.str());
}

// Fig. 4: Z(Ad) with Z = a - b log10 Ad for Ad > 1 (paper: a = 3.915, b = 1.113). The paper also names an
// asymptote for Ad > 20 (Z ≈ 2.09 above Ad = 100) that its line (1.69 at Ad = 100) cannot follow, so its fit
// can only have seen the points below it: the fit over 1 ≤ Ad ≤ 20 (the window of the φ(Ad) fit) is reported
// beside the paper's one ("below_asymptote" in z_ad_fit.json).
void fig_z_ad(Context& cx, const fs::path& dir) {
  const auto runs = ensemble(cx);
  const auto fit = analysis::fit_coordination(runs);
  analysis::EnsembleOptions window;
  window.z_range = {1.0, 20.0};
  const auto fit20 = analysis::fit_coordination(runs, window);
  io::write_text_atomically(dir / "z_ad.csv", analysis::ensemble_csv(runs));
  json j = analysis::to_json(fit);
  j["paper"] = {{"a", paper::z_a}, {"b", paper::z_b}};
  j["below_asymptote"] = analysis::to_json(fit20);
  j["below_asymptote"]["ad_range"] = {1.0, 20.0};
  io::write_text_atomically(dir / "z_ad_fit.json", j.dump(2) + "\n");
  std::ostringstream gp;
  gp << "set title \"Fig. 4: Z(Ad) with the fit Z = a - b log10 Ad (Ad > 1); dotted: the isostatic limits d + 1 "
        "and 2d\\n"
     << caption() << "\" font ',10'\n"
     << "set logscale x\nset format x '10^{%L}'\nset xlabel 'Ad = ω / (2 ρ_p U0² R)'\nset ylabel 'Z'\nset yrange [0:7]\nset arrow from 1, "
        "graph 0 to 1, graph 1 "
        "nohead dt 2\nset key right top\n"
     << "plot '" << local(dir / "z_ad.csv") << "' every ::1 using 2:4 with points pt 6 title 'adem', (x > 1 ? "
     << paper::z_a << " - " << paper::z_b
     << " * log10(x) : NaN) title 'paper 3.915 - 1.113 log10 Ad' lw 2 dt 2 lc 'red'";
  if (fit.ok)
    gp << ", (x > 1 ? " << fit.a << " - " << fit.b << " * log10(x) : NaN) title 'adem fit " << fmt("%.3f", fit.a)
       << " - " << fmt("%.3f", fit.b) << " log10 Ad' lw 2 lc 'blue'";
  if (fit20.ok)
    gp << ", (x > 1 && x <= 20 ? " << fit20.a << " - " << fit20.b
       << " * log10(x) : NaN) title 'adem fit 1 <= Ad <= 20: " << fmt("%.3f", fit20.a) << " - " << fmt("%.3f", fit20.b)
       << " log10 Ad' lw 2 dt 4 lc 'dark-green'";
  gp << ", 4 notitle dt 3 lc 'black', 6 notitle dt 3 lc 'black'\n";
  plot(cx, dir / "z_ad.png", gp.str());
}

// The Table 3 cases, analysed (all seeds).
struct CaseAnalyses {
  std::vector<std::string> labels;                                     // a..g, in order
  std::map<std::string, std::vector<analysis::PackingAnalysis>> runs;  // label → one per seed
  std::map<std::string, double> ad;
  std::map<std::string, std::string> what;  // label → its parameters (case_parameters)
  // The legend entry of a case: "a (Ad = 48)".
  std::string key(const std::string& label) const { return label + " (Ad = " + fmt_g(ad.at(label)) + ")"; }
};
CaseAnalyses table3_cases(Context& cx) {
  CaseAnalyses out;
  const auto& pr = cx.plan("table3");
  for (const auto& r : rows_of(pr)) {
    const std::string label = r["label"].get<std::string>();
    if (!out.runs.count(label)) out.labels.push_back(label);
    out.runs[label].push_back(analyse_case(pr.second, r));
    out.ad[label] = r["adhesion_parameter"].get<double>();
    out.what[label] = case_parameters(case_of(pr, r));
  }
  return out;
}

const paper::Table3Row* paper_case(const std::string& label) {
  for (const auto& p : paper::table3)
    if (label == p.label) return &p;
  return nullptr;
}

// Table 3: φ, Z, the normal fit of P(Z) (mean, variance), mean ± sd over seeds, with the paper's values.
void fig_table3(Context& cx, const fs::path& dir) {
  const auto cs = table3_cases(cx);
  std::ostringstream csv, md;
  csv << "case,Ad,seeds,phi,phi_sd,phi_paper,Z,Z_sd,Z_paper,fit_mean,fit_mean_paper,fit_variance,fit_variance_paper\n";
  md << "| case | Ad | φ adem | φ paper | Z adem | Z paper | fit of Z adem | paper | variance adem | paper |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& label : cs.labels) {
    std::vector<double> phi, z, fm, fv;
    for (const auto& a : cs.runs.at(label)) {
      phi.push_back(a.volume_fraction);  // (analyse_case: the figures' reading)
      z.push_back(a.coordination_number);
      if (a.coordination.normal_fit.ok) {
        fm.push_back(a.coordination.normal_fit.mean);
        fv.push_back(a.coordination.normal_fit.variance);
      }
    }
    const auto P = mean_sd(phi), Z = mean_sd(z), FM = mean_sd(fm), FV = mean_sd(fv);
    const paper::Table3Row* pc = paper_case(label);
    csv << label << ',' << cs.ad.at(label) << ',' << P.n << ',' << P.mean << ',' << P.sd << ','
        << (pc ? pc->volume_fraction : nan) << ',' << Z.mean << ',' << Z.sd << ',' << (pc ? pc->coordination : nan)
        << ',' << FM.mean << ',' << (pc ? pc->fit_mean : nan) << ',' << FV.mean << ',' << (pc ? pc->fit_variance : nan)
        << '\n';
    md << "| " << label << " | " << fmt("%.3g", cs.ad.at(label)) << " | " << plus_minus(P, "%.3f") << " | "
       << (pc ? fmt("%.3f", pc->volume_fraction) : "") << " | " << plus_minus(Z, "%.2f") << " | "
       << (pc ? fmt("%.2f", pc->coordination) : "") << " | " << fmt("%.3f", FM.mean) << " | "
       << (pc ? fmt("%.3f", pc->fit_mean) : "") << " | " << fmt("%.3f", FV.mean) << " | "
       << (pc ? fmt("%.3f", pc->fit_variance) : "") << " |\n";
  }
  io::write_text_atomically(dir / "table3.csv", csv.str());
  io::write_text_atomically(dir / "table3.md", md.str());
  std::printf("%s", md.str().c_str());
  std::ostringstream gp;
  gp << "set multiplot layout 1,2 title \"Table 3: φ and Z of cases a–g (mean ± sd over the seeds) against the "
        "paper's\\n"
     << caption() << "\" font ',10'\n"
     << "set logscale x\nset format x '10^{%L}'\nset xlabel 'Ad'\nset key left bottom\nset ylabel 'φ'\n"
     << "plot '" << local(dir / "table3.csv")
     << "' every ::1 using 2:4:5 with yerrorbars pt 7 title 'adem', '' every ::1 "
     << "using 2:6 with points pt 6 ps 2 title 'paper'\nset ylabel 'Z'\nset key left bottom\n"
     << "plot '" << local(dir / "table3.csv")
     << "' every ::1 using 2:7:8 with yerrorbars pt 7 title 'adem', '' every ::1 "
     << "using 2:9 with points pt 6 ps 2 title 'paper'\nunset multiplot\n";
  plot(cx, dir / "table3.png", gp.str());
}

// Fig. 5: P(Z) of the Table 3 cases (pooled over seeds) with the normal fits.
void fig_z_distribution(Context& cx, const fs::path& dir) {
  const auto cs = table3_cases(cx);
  std::ostringstream csv, gp;
  csv << "case,Z,probability,fit_mean,fit_variance,fit_amplitude\n";
  gp << "set title \"Fig. 5: P(Z) of the Table 3 cases (pooled over the seeds) with their normal fits (lines)\" "
        "font ',10'\nset xlabel 'Z (contacts of a particle)'\nset ylabel 'P(Z)'\nset xrange [-0.5:10.5]\n"
        "set key right top\nplot ";
  int k = 0;
  for (const auto& label : cs.labels) {
    std::vector<double> count;
    double n = 0.0;
    for (const auto& a : cs.runs.at(label)) {
      const auto& d = a.coordination.distribution;
      if (count.size() < d.size()) count.resize(d.size(), 0.0);
      for (std::size_t z = 0; z < d.size(); ++z) {
        count[z] += static_cast<double>(d[z]);
        n += static_cast<double>(d[z]);
      }
    }
    std::vector<double> prob(count.size());
    for (std::size_t z = 0; z < count.size(); ++z) prob[z] = n > 0 ? count[z] / n : 0.0;
    const auto fit = analysis::fit_normal_to_histogram(prob);
    for (std::size_t z = 0; z < prob.size(); ++z)
      csv << label << ',' << z << ',' << prob[z] << ',' << fit.mean << ',' << fit.variance << ',' << fit.amplitude
          << '\n';
    gp << (k ? ", " : "") << "'" << local(dir / "z_distribution.csv") << "' every ::1 using ((strcol(1) eq '" << label
       << "') ? $2 : NaN):3 with points pt 7 lc " << k + 1 << " title '" << cs.key(label) << "'";
    if (fit.ok)
      gp << ", " << fit.amplitude << " / sqrt(2 * pi * " << fit.variance << ") * exp(-(x - " << fit.mean
         << ")**2 / (2 * " << fit.variance << ")) lc " << k + 1 << " notitle";
    ++k;
  }
  gp << "\n";
  io::write_text_atomically(dir / "z_distribution.csv", csv.str());
  plot(cx, dir / "z_distribution.png", gp.str());
}

// Fig. 6: g(r) of the Table 3 cases (first seed).
void fig_gr(Context& cx, const fs::path& dir) {
  const auto cs = table3_cases(cx);
  std::ostringstream csv, gp;
  csv << "case,r_over_d,g,error\n";
  for (const auto& label : cs.labels) {
    const auto& rdf = cs.runs.at(label).front().rdf;
    for (std::size_t b = 0; b < rdf.r.size(); ++b)
      csv << label << ',' << rdf.r[b] / rdf.diameter << ',' << rdf.g[b] << ',' << rdf.error[b] << '\n';
  }
  io::write_text_atomically(dir / "gr.csv", csv.str());
  gp << "set title \"Fig. 6: radial distribution g(r) of the Table 3 cases (first seed)\" font ',10'\n"
        "set xlabel 'r / d (centre distance in diameters)'\nset ylabel 'g(r) (shifted by 2 per case)'\n"
        "set xrange [0:5]\nset key right top\nplot ";
  int k = 0;
  for (const auto& label : cs.labels) {
    gp << (k ? ", " : "") << "'" << local(dir / "gr.csv") << "' every ::1 using ((strcol(1) eq '" << label
       << "') ? $2 : NaN):($3 + " << 2 * k << ") with lines lw 1.5 title '" << cs.key(label) << "'";
    ++k;
  }
  gp << "\n";
  plot(cx, dir / "gr.png", gp.str());
}

// The φ(z) and Z(z) profiles of one packing per regime (Table 3 a: asymptotic, c: adhesion, e: RLP, f: RCP; the
// first seed), against the height in diameters, with each packing's slab under the mean surface, its top slab
// and its bulk plateau (docs/analysis.md, "Profiles and the readings of the slab").
void fig_profiles(Context& cx, const fs::path& dir) {
  const auto cs = table3_cases(cx);
  std::ostringstream csv, lines, gp;
  csv << "case,Ad,z_over_d,phi,Z,particles\n";
  lines << "case,reading,lo_over_d,hi_over_d,phi\n";
  std::vector<std::string> shown;
  std::map<std::string, std::pair<double, double>> surface_slab, top_slab;  // [lo, hi] / d
  for (const char* label : {"a", "c", "e", "f"}) {
    if (!cs.runs.count(label)) continue;
    shown.push_back(label);
    const auto& pa = cs.runs.at(label).front().profile;
    {
      const double dd = pa.profile.diameter;
      const auto& s = pa.reading(analysis::figure_reading).slab;
      const auto& t = pa.reading(analysis::Reading::top).slab;
      surface_slab[label] = {s.lo / dd, s.hi / dd};
      top_slab[label] = {t.lo / dd, t.hi / dd};
    }
    const double d = pa.profile.diameter;
    for (std::size_t b = 0; b < pa.profile.phi.size(); ++b)
      csv << label << ',' << cs.ad.at(label) << ',' << 0.5 * (pa.profile.lo[b] + pa.profile.hi[b]) / d << ','
          << pa.profile.phi[b] << ',' << pa.profile.coordination[b] << ',' << pa.profile.particles[b] << '\n';
    for (analysis::Reading r : analysis::all_readings) {
      const auto& sr = pa.reading(r);
      if (!sr.available) continue;
      lines << label << ',' << analysis::to_string(r) << ',' << sr.slab.lo / d << ',' << sr.slab.hi / d << ',' << sr.phi
            << '\n';
    }
  }
  io::write_text_atomically(dir / "profiles.csv", csv.str());
  io::write_text_atomically(dir / "profile_readings.csv", lines.str());
  gp << "set multiplot layout 1," << std::max<std::size_t>(1, shown.size()) << " title \"φ(z) in layers of "
     << fmt_g(analysis::default_profile_bin_d) << " d (first seed); green: the slab 0.3h–0.8h of the figures' reading ("
     << analysis::to_string(analysis::figure_reading) << "), grey dashed: that of the top reading\" font ',10'\n"
     << "set xlabel 'φ(z)'\nset ylabel 'z / d (height in diameters)'\nset xrange [0:0.8]\nset key bottom right\n";
  for (const auto& label : shown) {
    // The slabs: the figures' reading (solid) and the top reading (dashed).
    gp << "unset arrow\n";
    for (double z : {surface_slab[label].first, surface_slab[label].second})
      gp << "set arrow from 0," << z << " to 0.8," << z << " nohead lc 'dark-green' lw 1.5\n";
    for (double z : {top_slab[label].first, top_slab[label].second})
      gp << "set arrow from 0," << z << " to 0.8," << z << " nohead lc 'gray50' dt 2\n";
    gp << "set title \"(" << label << ") " << cs.what.at(label) << "\" font ',8'\nplot '" << local(dir / "profiles.csv")
       << "' every ::1 using ((strcol(1) eq '" << label << "') ? $4 : NaN):3 with lines lw 1.5 title 'φ(z)'\n";
  }
  gp << "unset multiplot\n";
  plot(cx, dir / "profiles.png", gp.str());
  cx.notes.push_back("profiles: green the slab of the figures' reading (" +
                     std::string(analysis::to_string(analysis::figure_reading)) +
                     "), dashed the top reading's; every reading's slab and phi in profile_readings.csv");
}

// Fig. 7: signed normal forces (paper sign: > 0 attractive) of cases a, c, e, g: distributions and networks.
void fig_signed_forces(Context& cx, const fs::path& dir) {
  const auto cs = table3_cases(cx);
  const auto& pr = cx.plan("table3");
  std::ostringstream csv, gp, net;
  csv << "case,f_lo,f_hi,density\n";
  // The paper's panels are cases a, c, e, g; a plan without some of them (the quick one has a–e) draws the others
  // and the title says which are missing.
  std::vector<std::string> shown, missing;
  for (const char* label : {"a", "c", "e", "g"}) (cs.runs.count(label) ? shown : missing).push_back(label);
  std::string missing_text;
  for (const auto& m : missing) missing_text += (missing_text.empty() ? "" : ", ") + m;
  gp << "set multiplot layout 2,2 title \"Fig. 7: normal-force networks (first seed), each contact coloured by "
        "f = F_n / <|F_n|> (> 0 attractive)"
     << (missing.empty() ? "" : "; not in this plan: " + missing_text) << "\" font ',10'\n"
     << "unset key\nset palette defined (-2 'blue', 0 'grey', 2 'red')\nset cbrange [-2:2]\n"
        "set cblabel 'f'\nset colorbox vertical user origin graph 1.08, graph 0.2 size graph 0.04, graph 0.6\n"
        "set rmargin 8\nset view 70,30\nset xyplane at 0\nset xlabel 'x [µm]'\nset ylabel 'y [µm]'\n";
  for (const auto& label_text : shown) {
    const char* label = label_text.c_str();
    const auto& a = cs.runs.at(label).front();
    const auto& sn = a.forces.signed_normal;
    for (std::size_t b = 0; b < sn.linear.centre.size(); ++b)
      csv << label << ',' << sn.linear.lo[b] << ',' << sn.linear.hi[b] << ',' << sn.linear.density[b] << '\n';
    // The network: every particle–particle contact, coloured by its signed normalised force.
    for (const auto& r : rows_of(pr)) {
      if (r["label"].get<std::string>() != label) continue;
      const auto p = analysis::read_packing(pr.second / r["dir"].get<std::string>() / "packing.h5").packing;
      std::ostringstream n;
      n << "x_um,y_um,z_um,dx_um,dy_um,dz_um,f\n";
      if (p.contacts && sn.mean_magnitude > 0)
        for (const auto& c : *p.contacts) {
          if (c.j < 0) continue;
          const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
          const Vec3 d = analysis::separation(p, i, j);
          n << p.position[i].x() * 1e6 << ',' << p.position[i].y() * 1e6 << ',' << p.position[i].z() * 1e6 << ','
            << d.x() * 1e6 << ',' << d.y() * 1e6 << ',' << d.z() * 1e6 << ',' << -c.normal_force / sn.mean_magnitude
            << '\n';
        }
      const fs::path f = dir / (std::string("signed_network_") + label + ".csv");
      io::write_text_atomically(f, n.str());
      gp << "set title \"(" << label << ") " << cs.what.at(label) << "\" font ',9'\nsplot '" << local(f)
         << "' every ::1 using 1:2:3:4:5:6:7 with vectors nohead lw 1 lc palette\n";
      break;
    }
  }
  gp << "unset multiplot\n";
  io::write_text_atomically(dir / "signed_forces.csv", csv.str());
  plot(cx, dir / "signed_networks.png", gp.str());
  std::ostringstream gh;
  gh << "set title \"Fig. 7: distribution of the signed normal force (first seed)"
     << (missing.empty() ? "" : "; not in this plan: " + missing_text) << "\" font ',10'\n"
     << "set xlabel 'f = F_n / <|F_n|>  (> 0 attractive)'\nset ylabel 'P(f)'\nset logscale y\nset key right top\nplot ";
  int k = 0;
  for (const auto& label : shown) {
    gh << (k++ ? ", " : "") << "'" << local(dir / "signed_forces.csv") << "' every ::1 using ((strcol(1) eq '" << label
       << "') ? ($2 + $3) / 2 : NaN):($4 > 0 ? $4 : NaN) with linespoints title '" << cs.key(label) << "'";
  }
  gh << "\n";
  plot(cx, dir / "signed_forces.png", gh.str());
}

// Fig. 8: unsigned normal and tangential P(f) with the tail fits (paper: θ = 0.879, β = 0.839 normal; θ = 0.848,
// β = 0.888 tangential).
void fig_unsigned_forces(Context& cx, const fs::path& dir) {
  const auto cs = table3_cases(cx);
  std::ostringstream csv, fits, md;
  csv << "case,kind,f,density\n";
  fits << "case,kind,theta,theta_error,beta,beta_error,theta_paper,beta_paper\n";
  md << "| case | normal θ | normal β | tangential θ | tangential β |\n|---|---|---|---|---|\n";
  for (const auto& label : cs.labels) {
    const auto& fa = cs.runs.at(label).front().forces;
    md << "| " << label;
    for (const auto* kind : {"normal", "tangential"}) {
      const auto& d = std::string(kind) == "normal" ? fa.normal : fa.tangential;
      for (std::size_t b = 0; b < d.log.centre.size(); ++b)
        csv << label << ',' << kind << ',' << d.log.centre[b] << ',' << d.log.density[b] << '\n';
      const bool n = std::string(kind) == "normal";
      fits << label << ',' << kind << ',' << d.fits.small.theta << ',' << d.fits.small.theta_error << ','
           << d.fits.large.rate << ',' << d.fits.large.rate_error << ','
           << (n ? paper::theta_normal : paper::theta_tangential) << ','
           << (n ? paper::beta_normal : paper::beta_tangential) << '\n';
      md << " | "
         << (d.fits.small.ok ? fmt("%.3f", d.fits.small.theta) + " ± " + fmt("%.3f", d.fits.small.theta_error) : "—")
         << " | "
         << (d.fits.large.ok ? fmt("%.3f", d.fits.large.rate) + " ± " + fmt("%.3f", d.fits.large.rate_error) : "—");
    }
    md << " |\n";
  }
  md << "| paper | " << paper::theta_normal << " | " << paper::beta_normal << " | " << paper::theta_tangential << " | "
     << paper::beta_tangential << " |\n";
  io::write_text_atomically(dir / "unsigned_forces.csv", csv.str());
  io::write_text_atomically(dir / "force_tail_fits.csv", fits.str());
  io::write_text_atomically(dir / "force_tail_fits.md", md.str());
  std::printf("%s", md.str().c_str());
  // Each case's two fits drawn over their ranges (P(f) = fraction·f^θ e^{-βf - ln norm}, analysis/forces.hpp; the
  // large-force range runs to the largest force, drawn to f = 20), and the paper's exponents as black guides
  // through case a's fits: f^θ at the top of its small-force range, e^{-βf} at the foot of its large-force range.
  constexpr double f_drawn = 20.0;  // the open large-force range drawn up to here
  std::ostringstream gp;
  gp << "set multiplot layout 1,2 title \"Fig. 8: P(f) of the unsigned contact forces (first seed) with the tail fits "
        "P ∝ f^{θ} (small f) and P ∝ exp(-βf) (large f): dashed ours, black the paper's exponents\" font ',10'\n"
     << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset ylabel 'P(f)'\n"
        "set key left bottom font ',9'\nset yrange [1e-4:*]\n";
  for (const char* kind : {"normal", "tangential"}) {
    const bool n = std::string(kind) == "normal";
    gp << "set title '" << kind << "'\nset xlabel '" << (n ? "f = |F_n| / <|F_n|>" : "f = |F_t| / <|F_t|>")
       << "'\nplot ";
    int k = 0;
    for (const auto& label : cs.labels) {
      const auto& fa = cs.runs.at(label).front().forces;
      const auto& d = n ? fa.normal : fa.tangential;
      ++k;
      gp << (k > 1 ? ", " : "") << "'" << local(dir / "unsigned_forces.csv") << "' every ::1 using ((strcol(1) eq '"
         << label << "' && strcol(2) eq '" << kind << "') ? $3 : NaN):($4 > 0 ? $4 : NaN) with points pt 7 ps 0.6 lc "
         << k << " title '" << cs.key(label) << "'";
      for (const auto* g : {&d.fits.small, &d.fits.large})
        if (g->ok)
          gp << ", " << workflow::gnuplot_fit_density(*g, f_drawn) << " with lines dt 2 lw 1.5 lc " << k << " notitle";
    }
    if (!cs.labels.empty()) {
      const auto& fa = cs.runs.at(cs.labels.front()).front().forces;
      const auto& d = n ? fa.normal : fa.tangential;
      const double theta = n ? paper::theta_normal : paper::theta_tangential;
      const double beta = n ? paper::beta_normal : paper::beta_tangential;
      const auto& sm = d.fits.small;
      const auto& lg = d.fits.large;
      if (sm.ok)
        gp << ", (x >= " << sm.lo << " && x <= " << sm.hi << " ? " << analysis::fit_density(sm, sm.hi) << " * (x / "
           << sm.hi << ")**" << theta << " : NaN) with lines lw 2 lc 'black' title 'paper θ = " << theta << "'";
      if (lg.ok)
        gp << ", (x >= " << lg.lo << " && x <= " << f_drawn << " ? " << analysis::fit_density(lg, lg.lo) << " * exp(-"
           << beta << " * (x - " << lg.lo << ")) : NaN) with lines lw 2 dt 4 lc 'black' title 'paper β = " << beta
           << "'";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  plot(cx, dir / "unsigned_forces.png", gp.str());
}

// Table 1: L = 20 r_p vs 40 r_p.
void fig_table1(Context& cx, const fs::path& dir) {
  const auto& pr = cx.plan("table1");
  std::map<std::string, std::vector<double>> phi, z;
  std::vector<std::string> order;
  for (const auto& r : rows_of(pr)) {
    const std::string l = r["label"].get<std::string>();
    if (!phi.count(l)) order.push_back(l);
    phi[l].push_back(phi_of(r));
    z[l].push_back(z_of(r));
  }
  std::ostringstream csv, md;
  csv << "row,seeds,phi,phi_sd,phi_paper,Z,Z_sd,Z_paper\n";
  md << "| row | φ adem | φ paper | Z adem | Z paper |\n|---|---|---|---|---|\n";
  for (const auto& l : order) {
    const auto P = mean_sd(phi[l]), Z = mean_sd(z[l]);
    double pp = nan, pz = nan;
    for (const auto& row : paper::table1)
      if (l == row.label) pp = row.volume_fraction, pz = row.coordination;
    csv << l << ',' << P.n << ',' << P.mean << ',' << P.sd << ',' << pp << ',' << Z.mean << ',' << Z.sd << ',' << pz
        << '\n';
    md << "| " << l << " | " << plus_minus(P, "%.3f") << " | " << fmt("%.3f", pp) << " | " << plus_minus(Z, "%.2f")
       << " | " << fmt("%.2f", pz) << " |\n";
  }
  io::write_text_atomically(dir / "table1.csv", csv.str());
  io::write_text_atomically(dir / "table1.md", md.str());
  std::printf("%s", md.str().c_str());
  std::ostringstream gp;
  gp << "set style data histograms\nset style histogram errorbars gap 2 lw 1\nset style fill solid 0.5\n"
        "set ylabel 'phi'\nset yrange [0:0.5]\nset key left top\nplot '"
     << local(dir / "table1.csv")
     << "' every ::1 using 3:4:xtic(1) title 'adem', '' every ::1 using 5:(0) title 'paper'\n";
  plot(cx, dir / "table1.png", gp.str());
}

// Fig. 10: the two-particle equilibrium diagram (adem equilibrium diagram with its defaults) in the material of the
// figures' profile and --set: under a reading with a fixed ξ_crit length its rolling lines are one per size, as the
// paper's Fig. 10 draws them (docs/equilibrium.md).
void fig_equilibrium(Context& cx, const fs::path& dir) {
  scene::SceneConfig cfg;
  for (const auto& [k, v] : cx.profile.keys) scene::apply_override(cfg, k + "=" + v);
  for (const auto& a : cx.settings.sets) scene::apply_override(cfg, a);
  // This very binary through /proc/<our pid>/exe (we wait for the shell, so it stays valid): it runs even when
  // the file on disk has been rebuilt or deleted since we started (as in the sweep runner).
  const std::string exe = "/proc/" + std::to_string(::getpid()) + "/exe";
  std::string cmd = "'" + exe + "' equilibrium diagram --out '" + dir.string() + "'";
  for (const contact::MaterialField& f : contact::material_fields)
    cmd.append(" ").append(common::option_name(f.name)).append(" ").append(common::printf_string("%.17g", cfg.material.*f.member));
  cmd.append(" > '").append((dir / "equilibrium.log").string()).append("' 2>&1");
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error("the equilibrium diagram failed (see " + (dir / "equilibrium.log").string() + ")");
  const double xi = cfg.material.critical_rolling_length;
  cx.notes.push_back(xi > 0.0 ? "the rolling yield xi_crit = " + fmt_g(xi) + " m for every size: one rolling line per size"
                              : "the rolling yield xi_crit = " + fmt_g(cfg.material.critical_rolling_angle) +
                                    " R: one rolling line for every size in F/F_C");
}

struct Figure {
  const char* name;
  const char* what;
  void (*make)(Context&, const fs::path&);
  const char* plans;  // the plans it runs, space-separated (Context::plan refuses any other)
};
constexpr Figure figures[] = {
    {"structure", "Fig. 1: packing structures and contact networks coloured by Z", fig_structure, "structure"},
    {"phi-u-omega", "Fig. 2: phi(U0, omega) for r_p = 1, 5, 10, 50 um", fig_phi_u_omega, "phi-u-omega"},
    {"phi-ad", "Fig. 3: phi(Ad) with the fit phi_RCP - phi = alpha Ad^lambda", fig_phi_ad, "phi-u-omega high-ad"},
    {"z-ad", "Fig. 4: Z(Ad) with the fit Z = a - b log10 Ad (Ad > 1)", fig_z_ad, "phi-u-omega high-ad"},
    {"z-distribution", "Fig. 5: P(Z) of the Table 3 cases with normal fits", fig_z_distribution, "table3"},
    {"table3", "Table 3: phi, Z and the normal fit of P(Z) for cases a-g", fig_table3, "table3"},
    {"gr", "Fig. 6: g(r) of the Table 3 cases", fig_gr, "table3"},
    {"signed-forces", "Fig. 7: signed normal force networks and distributions (cases a, c, e, g)", fig_signed_forces,
     "table3"},
    {"unsigned-forces", "Fig. 8: unsigned normal/tangential P(f) with the tail fits", fig_unsigned_forces, "table3"},
    {"equilibrium", "Figs. 9, 10: force-balance schematic and two-particle equilibrium diagram", fig_equilibrium, ""},
    {"table1", "Table 1: L = 20 r_p vs 40 r_p", fig_table1, "table1"},
    {"profiles", "phi(z) profiles of one packing per regime (Table 3 a, c, e, f)", fig_profiles, "table3"},
};

std::vector<std::string> words_of(const char* list) {
  std::vector<std::string> out;
  std::istringstream in(list);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

std::vector<FigureInfo> list() {
  std::vector<FigureInfo> out;
  for (const auto& f : figures) out.push_back({f.name, f.what});
  return out;
}

json make(const Options& o) {
  std::vector<const Figure*> chosen;
  for (const auto& f : figures)
    if (o.name == "all" || o.name == f.name) chosen.push_back(&f);
  if (chosen.empty()) throw InputError("", "unknown figure '" + o.name + "' (see adem figure --list)");
  if (o.out.empty()) throw InputError("out", "is required (the results folder)");
  if (!fs::exists(o.plans)) throw InputError("plans", "no plan folder " + o.plans.string());
  if (!(o.min_ad >= 0.0) || !std::isfinite(o.min_ad)) throw InputError("min-ad", "must be a finite Ad >= 0");
  if (o.jobs < 1) throw InputError("jobs", "must be >= 1");
  Context cx;
  cx.out = o.out;
  cx.plans = o.plans;
  cx.quick = o.quick;
  cx.min_ad = o.min_ad;
  cx.jobs = o.jobs;
  cx.settings = {o.profile, o.sets};
  {  // every --set names a scene key and a value in its range, before anything runs
    scene::SceneConfig cfg;
    for (const auto& a : o.sets) scene::apply_override(cfg, a);
    scene::resolve(cfg);
  }
  // The figures' profile: the one the figure plans name (the plans folder's paper-profile.toml), or --profile; a
  // plan naming another is said below.
  {
    const fs::path named = cx.plans / paper_profile_file;
    cx.profile = workflow::choose_profile(o.profile, fs::exists(named) ? named : fs::path());
  }
  cx.costs = workflow::read_costs(cx.plans / "costs.json");
  // The folder's index: the figures made now replace their entries, the others stay as an earlier run into the
  // same folder left them (each entry says with which --quick and --min-ad it was made, and what was left out).
  std::map<std::string, json> entries;
  const fs::path index_file = cx.out / "figures.json";
  if (fs::exists(index_file)) {
    std::ifstream in(index_file);
    const json old = json::parse(in, nullptr, false);
    if (old.is_object() && old.contains("figures") && old["figures"].is_array())
      for (const auto& e : old["figures"])
        if (e.is_object() && e.contains("figure") && e["figure"].is_string())
          entries[e["figure"].get<std::string>()] = e;
  }
  const auto t0 = std::chrono::steady_clock::now();
  // What every figure's phi and Z are (docs/reproduction.md, "The protocol" and "Which reading of the slab"), and
  // the readings of the model they run under (docs/reproduction.md, "The profile").
  std::printf("%s\n", caption().c_str());
  std::printf("profile: %s\n", workflow::describe(cx.profile).c_str());
  if (!o.sets.empty()) {
    std::string all;
    for (const auto& a : o.sets) all.append(" ").append(a);
    std::printf("set in every case:%s\n", all.c_str());
  }
  // The estimate of the whole command: every plan the chosen figures run, one after another (docs/sweeps.md,
  // "Estimates"); each plan prints its own again when it starts.
  {
    std::vector<std::string> names;
    for (const auto* f : chosen)
      for (const auto& n : words_of(f->plans))
        if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    std::vector<workflow::SweepPlan> loaded;  // kept while the estimate points into them
    loaded.reserve(names.size());
    std::vector<workflow::Estimate> parts;
    for (const auto& n : names) {
      loaded.push_back(cx.load(n).first);
      if (workflow::describe(loaded.back().profile) != workflow::describe(cx.profile))
        std::printf("  plan %s: profile %s\n", n.c_str(), workflow::describe(loaded.back().profile).c_str());
      std::vector<const workflow::SweepCase*> todo;
      for (const auto* c : Context::run_order(loaded.back()))
        if (!workflow::case_finished(cx.plan_dir(n), *c)) todo.push_back(c);
      parts.push_back(workflow::estimate(todo, cx.costs, cx.jobs));
    }
    const workflow::Estimate total = workflow::one_after_another(parts);
    if (workflow::worth_saying(total))
      std::printf("%zu plan%s, %zu cases to run; %s\n", names.size(), names.size() == 1 ? "" : "s", total.cases,
                  workflow::describe(total, cx.jobs).c_str());
    std::fflush(stdout);
  }
  std::vector<std::string> said;
  for (const auto* f : chosen) {
    const fs::path dir = cx.out / f->name;
    fs::create_directories(dir);
    std::printf("== %s: %s\n", f->name, f->what);
    std::fflush(stdout);
    cx.used.clear();
    cx.notes.clear();
    cx.allowed = words_of(f->plans);
    const auto t = std::chrono::steady_clock::now();
    f->make(cx, dir);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    std::vector<std::string> notes;
    for (const auto& p : cx.used)
      if (auto it = cx.plan_notes.find(p); it != cx.plan_notes.end())
        notes.insert(notes.end(), it->second.begin(), it->second.end());
    notes.insert(notes.end(), cx.notes.begin(), cx.notes.end());
    for (const auto& n : notes)
      if (std::find(said.begin(), said.end(), n) == said.end()) said.push_back(n);
    entries[f->name] = {
        {"figure", f->name},  {"what", f->what}, {"dir", f->name},
        {"files", files},     {"seconds", s},    {"quick", o.quick},
        {"min_ad", o.min_ad}, {"notes", notes},  {"reading", analysis::to_string(analysis::figure_reading)},
        {"profile", workflow::to_json(cx.profile)}, {"sets", o.sets}};
    std::printf("   -> %s/ (%.1f s)\n", dir.c_str(), s);
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  json index = json::array();
  for (const auto& f : figures)
    if (auto it = entries.find(f.name); it != entries.end()) index.push_back(it->second);
  const json out = {{"figures", index}, {"seconds", total}};
  io::write_text_atomically(index_file, out.dump(2) + "\n");
  for (const auto& n : said) std::printf("note: %s\n", n.c_str());
  std::printf("figures in %s (index: figures.json), %.0f s\n", cx.out.c_str(), total);
  return out;
}

}  // namespace adem::figures
