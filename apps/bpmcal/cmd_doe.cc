// bpmcal doe: design of experiments. `doe plan` writes a run table (Box-Behnken, full factorial,
// central composite); `doe analyze` fits response surfaces, prints ANOVA tables and finds the
// desirability optimum. `doe run` comes with the discharge simulation (discharge/doe_runner.h
// holds the resumable batch runner it will use).
#include <iostream>
#include <memory>

#include "bond_model/atomic_file.h"
#include "bond_model/error.h"
#include "command.h"
#include "discharge/doe_analysis.h"
#include "discharge/doe_design.h"
#include "discharge/doe_report.h"

namespace {

struct PlanArgs {
  std::string design = "box-behnken";
  std::vector<std::string> factors;
  int center = -1;
  std::string alpha = "face";
  bool randomize = false;
  std::uint64_t seed = 1;
  std::string out;
};

struct AnalyzeArgs {
  std::string results;
  std::vector<std::string> responses, goals, factors, drop;
  std::string coding, compare, out;
  bool reduce = false;
  double alpha = 0.05;
  double coded_limit = 1.0;
};

void RunPlanCommand(const PlanArgs& a) {
  bpm::doe::DesignOptions o;
  o.kind = bpm::doe::ParseDesignKind(a.design);
  o.center_points =
      a.center >= 0 ? a.center : (o.kind == bpm::doe::DesignKind::kFullFactorial ? 0 : 5);
  if (a.alpha == "rotatable")
    o.alpha = bpm::doe::CcdAlpha::kRotatable;
  else if (a.alpha != "face")
    bpm::ThrowInput("--alpha must be face or rotatable");
  o.randomize = a.randomize;
  o.seed = a.seed;
  std::vector<bpm::doe::Factor> factors;
  for (const auto& spec : a.factors) factors.push_back(bpm::doe::ParseFactorSpec(spec));
  const bpm::doe::Plan plan = bpm::doe::MakePlan(factors, o);
  bpm::WriteTextAtomically(a.out, bpm::doe::PlanCsv(plan));
  std::cout << "wrote " << a.out << ": " << bpm::doe::DesignName(o.kind) << ", " << plan.rows.size()
            << " runs (" << o.center_points << " centre points"
            << (o.randomize ? ", randomised with seed " + std::to_string(o.seed) : "") << ")\n";
}

void RunAnalyzeCommand(const AnalyzeArgs& a) {
  bpm::doe::AnalyzeOptions o;
  o.responses = a.responses;
  o.factors = a.factors;
  o.coding_file = a.coding;
  for (const auto& g : a.goals) o.goals.push_back(bpm::doe::ParseGoal(g));
  o.reduce = a.reduce;
  o.alpha = a.alpha;
  o.drop_terms = a.drop;
  o.coded_limit = a.coded_limit;
  o.published_anova_file = a.compare;
  const bpm::doe::Analysis analysis = bpm::doe::Analyze(a.results, o);
  std::cout << bpm::doe::AnalysisBrief(analysis);
  for (const auto& p : bpm::doe::WriteAnalysis(analysis, a.out))
    std::cout << "wrote " << p.string() << "\n";
}

void AddPlan(CLI::App* doe) {
  auto args = std::make_shared<PlanArgs>();
  auto* sub = doe->add_subcommand("plan", "Write a design's run table (coded and natural units)");
  sub->add_option("--design", args->design, "box-behnken | full-factorial | ccd")
      ->capture_default_str();
  sub->add_option("--factor", args->factors,
                  "NAME:LOW:HIGH[:LEVELS] (continuous) or NAME:level1,level2,level3 (categorical); "
                  "repeat per factor")
      ->required()
      ->take_all();
  sub->add_option("--center", args->center, "centre replicates (default 5; full factorial 0)");
  sub->add_option("--alpha", args->alpha, "ccd axial distance: face (1) or rotatable ((2^k)^1/4)")
      ->capture_default_str();
  sub->add_flag("--randomize", args->randomize, "shuffle the run order");
  sub->add_option("--seed", args->seed, "seed of the shuffle")->capture_default_str();
  sub->add_option("--out", args->out, "plan CSV to write")->required();
  sub->callback([args] { RunPlanCommand(*args); });
}

void AddAnalyze(CLI::App* doe) {
  auto args = std::make_shared<AnalyzeArgs>();
  auto* sub = doe->add_subcommand("analyze",
                                  "Fit quadratic response surfaces: ANOVA, optimum, contour plots");
  sub->add_option("results", args->results, "results CSV (a plan with response columns)")
      ->required();
  sub->add_option("--responses", args->responses, "response columns, e.g. Y1,Y2")
      ->required()
      ->delimiter(',');
  sub->add_option("--goals", args->goals,
                  "desirability goals, e.g. Y1:min,Y2:max or Y1:target=8.5 "
                  "(options :low=..:high=..:weight=..:importance=..)")
      ->delimiter(',');
  sub->add_option("--factors", args->factors,
                  "factor columns (default: NAME_coded columns, else X1, X2, ...)")
      ->delimiter(',');
  sub->add_option("--coding", args->coding,
                  "coding table factor,name,unit,coded,value for natural units");
  sub->add_flag("--reduce", args->reduce,
                "backward elimination of terms with p > alpha, keeping hierarchy");
  sub->add_option("--alpha", args->alpha, "significance level for --reduce")->capture_default_str();
  sub->add_option("--drop", args->drop, "terms to drop by name, e.g. X1*X2,X2^2")->delimiter(',');
  sub->add_option("--coded-limit", args->coded_limit,
                  "largest |coded value| accepted (rotatable CCD: alpha)")
      ->capture_default_str();
  sub->add_option("--compare-anova", args->compare,
                  "published ANOVA table to check against the data");
  sub->add_option("--out", args->out, "output folder")->required();
  sub->callback([args] { RunAnalyzeCommand(*args); });
}

}  // namespace

BPMCAL_REGISTER_COMMAND(60, [](CLI::App& app) {
  auto* doe =
      app.add_subcommand("doe", "Design of experiments: plan runs, analyse response surfaces");
  doe->require_subcommand(1);
  AddPlan(doe);
  AddAnalyze(doe);
});
