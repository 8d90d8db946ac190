#include "planner/planning/ompl_planner.h"

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <random>

#include <fmt/format.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "planner/planning/coarse_cost_to_go.h"
#include "planner/planning/grid_planner.h"
#include "planner/planning/path_refiner.h"
#include "tools/common/seed_stream.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace lagr::planner {
namespace {

Eigen::Vector2d ToPoint(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

// Everything a plan needs that OMPL's callbacks reach.
struct PlanContext {
  const CostMap* map = nullptr;
  Eigen::Vector2d start, goal;
  std::optional<CoarseCostToGo> coarse;       // cost-to-go to the goal
  std::optional<CoarseCostToGo> coarse_from;  // cost-to-come from the start
  double corridor_limit = 0.0;  // coarse cost through a point that is still "in the corridor"
  double corridor_fraction = 0.0;
  double goal_bias = 0.0;  // RRT*-family: share of samples that are the goal itself
  std::mt19937_64 rng;
  Eigen::Vector2d lo, hi;
  int64_t sample_tries = 0;  // informed rejection-sampling tries, for PlanResult

  double CostToGo(const Eigen::Vector2d& p) const {
    return coarse ? coarse->Estimate(p) : (p - goal).norm();
  }
  Eigen::Vector2d UniformPoint() { return UniformPointIn(lo, hi); }
  Eigen::Vector2d UniformPointIn(const Eigen::Vector2d& box_lo, const Eigen::Vector2d& box_hi) {
    std::uniform_real_distribution<double> ux(box_lo.x(), box_hi.x()), uy(box_lo.y(), box_hi.y());
    if (goal_bias > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng) < goal_bias) return goal;
    const double x = ux(rng);
    return {x, uy(rng)};
  }
};

class SegmentMotionValidator : public ob::MotionValidator {
 public:
  SegmentMotionValidator(const ob::SpaceInformationPtr& si, PlanContext* ctx) : ob::MotionValidator(si), ctx_(ctx) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = ctx_->map->SegmentIsFree(ToPoint(s1), ToPoint(s2));
    if (ok) ++valid_; else ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    // Bisect for the last free fraction (only approximate solutions use it).
    const Eigen::Vector2d a = ToPoint(s1), b = ToPoint(s2);
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (ctx_->map->SegmentIsFree(a, a + mid * (b - a)) ? lo : hi) = mid;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    last_valid.second = lo;
    return false;
  }

 private:
  PlanContext* ctx_;
};

class CellCostObjective : public ob::OptimizationObjective {
 public:
  CellCostObjective(const ob::SpaceInformationPtr& si, PlanContext* ctx) : ob::OptimizationObjective(si), ctx_(ctx) {
    description_ = "length + integral of cell cost";
    setCostToGoHeuristic([ctx](const ob::State* s, const ob::Goal*) { return ob::Cost(ctx->CostToGo(ToPoint(s))); });
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    const auto c = ctx_->map->SegmentCost(ToPoint(s1), ToPoint(s2));
    return c ? ob::Cost(*c) : infiniteCost();
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost((ToPoint(s1) - ToPoint(s2)).norm());  // every metre costs at least 1
  }
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int max_calls) const override;

 private:
  PlanContext* ctx_;
};

// Rejection sampling of the informed set {x : |start - x| + h(x) < c_best},
// with h the cost-to-go heuristic, drawing from our seeded RNG.
// Rejection tries for one informed sample. On every course of the suite a
// sample took at most about 300; a slice of the informed set so thin that 1000
// find nothing counts as empty.
constexpr unsigned int kMaxTriesPerSample = 1000;

class SeededInformedSampler : public ob::InformedSampler {
 public:
  SeededInformedSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int max_calls, PlanContext* ctx)
      : ob::InformedSampler(pdef, max_calls), ctx_(ctx) {}
  bool sampleUniform(ob::State* s, const ob::Cost& max_cost) override {
    return sampleUniform(s, ob::Cost(0.0), max_cost);
  }
  bool sampleUniform(ob::State* s, const ob::Cost& min_cost, const ob::Cost& max_cost) override {
    const bool bounded = std::isfinite(max_cost.value());
    // A slice inside one found empty is empty: BIT* asks for the same slice
    // again at every iteration, and without this each request repeated the
    // full rejection loop (a plan near the goal in a wood took minutes).
    if (bounded && min_cost.value() >= empty_min_ && max_cost.value() <= empty_max_) return false;
    // A share of the samples is drawn from the corridor around the coarse
    // optimum (coarse cost through the point within corridor_limit), the rest
    // from the whole informed set, which keeps BIT*'s asymptotic guarantee.
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const bool corridor = ctx_->coarse_from && u01(ctx_->rng) < ctx_->corridor_fraction;
    // Every path cheaper than max_cost is shorter than it (cost >= length), so
    // the informed set lies in the ellipse |p - start| + |p - goal| < max_cost
    // and in its bounding box: drawing there keeps the samples uniform over the
    // set, and a small set near the goal is not hunted for over the whole map
    // (which stalled BIT* when start and goal were close).
    Eigen::Vector2d box_lo = ctx_->lo, box_hi = ctx_->hi;
    if (bounded) {
      const Eigen::Vector2d centre = 0.5 * (ctx_->start + ctx_->goal);
      const Eigen::Vector2d half = Eigen::Vector2d::Constant(0.5 * max_cost.value());
      box_lo = box_lo.cwiseMax(centre - half);
      box_hi = box_hi.cwiseMin(centre + half);
      if (!(box_lo.array() < box_hi.array()).all()) return false;
    }
    const unsigned int max_tries = std::min(numIters_, kMaxTriesPerSample);
    for (unsigned int tries = 0; tries < max_tries; ++tries) {
      ++ctx_->sample_tries;
      const Eigen::Vector2d p = ctx_->UniformPointIn(box_lo, box_hi);
      auto* v = s->as<ob::RealVectorStateSpace::StateType>();
      v->values[0] = p.x();
      v->values[1] = p.y();
      if (corridor && ctx_->coarse->CoarseCost(p) + ctx_->coarse_from->CoarseCost(p) > ctx_->corridor_limit)
        continue;
      if (!bounded) return true;
      const double h = (p - ctx_->start).norm() + ctx_->CostToGo(p);
      if (h < max_cost.value() && h >= min_cost.value()) return true;
    }
    // Only a slice of the whole informed set counts as empty: a corridor
    // sample's failure says nothing about the rest of the set.
    if (bounded && !corridor) {
      empty_min_ = min_cost.value();
      empty_max_ = max_cost.value();
    }
    return false;
  }
  bool hasInformedMeasure() const override { return false; }
  double getInformedMeasure(const ob::Cost&) const override { return space_->getMeasure(); }

 private:
  PlanContext* ctx_;
  // The last slice [empty_min_, empty_max_) of the informed set found empty.
  double empty_min_ = std::numeric_limits<double>::infinity();
  double empty_max_ = -std::numeric_limits<double>::infinity();
};

ob::InformedSamplerPtr CellCostObjective::allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                                    unsigned int max_calls) const {
  return std::make_shared<SeededInformedSampler>(pdef, std::min(max_calls, 100000u), ctx_);
}

class SeededUniformSampler : public ob::StateSampler {
 public:
  SeededUniformSampler(const ob::StateSpace* space, PlanContext* ctx) : ob::StateSampler(space), ctx_(ctx) {}
  void sampleUniform(ob::State* s) override { Set(s, ctx_->UniformPoint()); }
  void sampleUniformNear(ob::State* s, const ob::State* near, double distance) override {
    std::uniform_real_distribution<double> u(-distance, distance);
    const double dx = u(ctx_->rng);
    Set(s, ToPoint(near) + Eigen::Vector2d(dx, u(ctx_->rng)));
    space_->enforceBounds(s);
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double stddev) override {
    std::normal_distribution<double> n(0.0, stddev);
    const double dx = n(ctx_->rng);
    Set(s, ToPoint(mean) + Eigen::Vector2d(dx, n(ctx_->rng)));
    space_->enforceBounds(s);
  }

 private:
  static void Set(ob::State* s, const Eigen::Vector2d& p) {
    auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    v->values[0] = p.x();
    v->values[1] = p.y();
  }
  PlanContext* ctx_;
};

}  // namespace

void SeedOmplOnce(uint64_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // OMPL rejects a zero seed; it only needs to be a fixed function of ours.
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(SplitMix64(seed) | 1u));
  });
}

OmplPlanner::OmplPlanner(const OmplPlannerOptions& options) : options_(options) {
  options_.Validate();
  SeedOmplOnce(static_cast<uint64_t>(options_.seed));
}

PlanResult OmplPlanner::Plan(const CostMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                             uint64_t plan_index) const {
  PlanResult result;
  if (map.IsLethalAt(start)) {
    result.message = fmt::format("start ({:.2f}, {:.2f}) is in a lethal cell", start.x(), start.y());
    return result;
  }
  if (map.IsLethalAt(goal)) {
    result.message = fmt::format("goal ({:.2f}, {:.2f}) is in a lethal cell", goal.x(), goal.y());
    return result;
  }
  const RefineOptions refine{options_.refine_rounds, options_.refine_max_segment_m};
  auto finish = [&](Path raw) {
    const auto raw_cost = ExactPathCost(map, raw);
    if (!raw_cost) {
      result.message = "planner returned a path through a lethal cell";
      return;
    }
    result.raw_cost = *raw_cost;
    result.path = options_.refine ? RefinePath(map, raw, refine) : std::move(raw);
    result.cost = *ExactPathCost(map, result.path);
    result.solved = true;
  };
  if (options_.planner == "grid") {
    auto plan = PlanOnGrid(map, start, goal);
    if (!plan) {
      result.message = "no grid path";
      return result;
    }
    finish(std::move(plan->path));
    return result;
  }

  PlanContext ctx;
  ctx.map = &map;
  ctx.start = start;
  ctx.goal = goal;
  ctx.rng.seed(SplitMix64(SplitMix64(static_cast<uint64_t>(options_.seed)) ^ plan_index));
  ctx.lo = map.geometry().origin_W_m;
  ctx.hi = map.geometry().max_W_m();
  if (options_.heuristic == "coarse_grid") {
    ctx.coarse.emplace(map, goal, options_.coarse_resolution_m);
    if (!std::isfinite(ctx.coarse->Estimate(start))) {
      result.message = "goal unreachable on the coarse map";
      return result;
    }
    if (options_.corridor_fraction > 0.0) {
      ctx.coarse_from.emplace(map, start, options_.coarse_resolution_m);
      ctx.corridor_fraction = options_.corridor_fraction;
      ctx.corridor_limit = (1.0 + options_.corridor_slack) * ctx.coarse->CoarseCost(start) +
                           2.0 * ctx.coarse->resolution_m();
    }
  }

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, ctx.lo.x());
  bounds.setLow(1, ctx.lo.y());
  // Keep samples strictly inside the grid's half-open extent.
  bounds.setHigh(0, ctx.hi.x() - 1e-6);
  bounds.setHigh(1, ctx.hi.y() - 1e-6);
  space->setBounds(bounds);
  space->setStateSamplerAllocator(
      [&ctx](const ob::StateSpace* s) { return std::make_shared<SeededUniformSampler>(s, &ctx); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&map](const ob::State* s) { return !map.IsLethalAt(ToPoint(s)); });
  si->setMotionValidator(std::make_shared<SegmentMotionValidator>(si, &ctx));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
  s[0] = start.x();
  s[1] = start.y();
  g[0] = goal.x();
  g[1] = goal.y();
  pdef->setStartAndGoalStates(s, g, 1e-6);
  auto objective = std::make_shared<CellCostObjective>(si, &ctx);
  pdef->setOptimizationObjective(objective);

  ob::PlannerPtr planner;
  if (options_.planner == "rrtstar" || options_.planner == "informed_rrtstar") {
    std::shared_ptr<og::RRTstar> rrt = options_.planner == "rrtstar" ? std::make_shared<og::RRTstar>(si)
                                                                     : std::make_shared<og::InformedRRTstar>(si);
    rrt->setGoalBias(0.0);  // its only draw from OMPL's global RNG; our sampler biases instead
    ctx.goal_bias = 0.05;
    rrt->setRewireFactor(options_.rewire_factor);
    rrt->setRange(5.0);
    planner = rrt;
  } else {
    std::shared_ptr<og::BITstar> bit = options_.planner == "bitstar" ? std::make_shared<og::BITstar>(si)
                                                                     : std::make_shared<og::ABITstar>(si);
    bit->setName(options_.planner == "bitstar" ? "kBITstar" : "kABITstar");  // OMPL reserves the plain names for r-disc
    bit->setSamplesPerBatch(static_cast<unsigned int>(options_.samples_per_batch));
    bit->setRewireFactor(options_.rewire_factor);
    bit->setUseKNearest(true);
    // No graph pruning: OMPL 1.6 (Debian 12) can prune the start and goal of
    // a trivial start-goal solution when the heuristic is exact, and
    // publishSolution() then dereferences a freed vertex (SIGSEGV in
    // BITstar::Vertex::state(); ompl/ompl#949, fixed after 1.6 by #1070). It
    // crashed barrier's learn run 3 here.
    bit->setPruning(false);
    bit->setStopOnSolnImprovement(false);
    planner = bit;
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  int checks = 0;
  const int budget = options_.budget_iterations;
  const ob::PlannerTerminationCondition ptc([&checks, budget] { return ++checks > budget; });
  const ob::PlannerStatus status = planner->solve(ptc);
  result.iterations = std::min(checks, budget);
  result.sample_tries = ctx.sample_tries;
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
    result.message = fmt::format("{}: no exact solution in {} iterations ({})", options_.planner, budget,
                                 status.asString());
    return result;
  }
  auto* geometric = pdef->getSolutionPath()->as<og::PathGeometric>();
  Path raw;
  for (const ob::State* st : geometric->getStates()) raw.points_W_m.push_back(ToPoint(st));
  finish(std::move(raw));
  return result;
}

}  // namespace lagr::planner
