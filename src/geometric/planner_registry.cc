#include "snav/geometric/planner_registry.h"

#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <mutex>
#include <stdexcept>

namespace snav::geometric {
namespace {

// OMPL keeps each planner's generator protected: a thin subclass reseeds it.
template <typename P>
class Seeded : public P {
 public:
  Seeded(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) : P(si) {
    this->rng_.setLocalSeed(seed);
  }
};

}  // namespace

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names = {"informedrrtstar", "rrtstar", "rrtconnect",
                                                 "bitstar", "prmstar"};
  return names;
}

ompl::base::PlannerPtr make_planner(const std::string& name,
                                    const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) {
  if (name == "informedrrtstar")
    return std::make_shared<Seeded<ompl::geometric::InformedRRTstar>>(si, seed);
  if (name == "rrtstar") return std::make_shared<Seeded<ompl::geometric::RRTstar>>(si, seed);
  if (name == "rrtconnect") return std::make_shared<Seeded<ompl::geometric::RRTConnect>>(si, seed);
  if (name == "prmstar") return std::make_shared<Seeded<ompl::geometric::PRMstar>>(si, seed);
  if (name == "bitstar")
    return std::make_shared<ompl::geometric::BITstar>(si);  // samples through our sampler
  check_planner_name(name);
  return nullptr;  // not reached: check_planner_name throws for names not handled above
}

void check_planner_name(const std::string& name) {
  std::string all;
  for (const auto& n : planner_names()) {
    if (n == name) return;
    all += (all.empty() ? "" : ", ") + n;
  }
  throw std::invalid_argument("unknown planner '" + name + "': use one of " + all);
}

void init_ompl(std::uint32_t process_seed) {
  static std::once_flag once;
  std::call_once(once, [process_seed] {
    ompl::RNG::setSeed(process_seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  });
}

}  // namespace snav::geometric
