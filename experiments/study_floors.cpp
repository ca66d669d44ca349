#include "experiments/study_floors.hpp"

#include <algorithm>

namespace gaitlab {

StudyFloors study_floors(const StudyContext& context) {
  const StudyDefinition& study = context.study();
  StudyFloors floors;
  bool direct = false;
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    floors.unperturbed.push_back(context.unperturbed(a));
    direct = direct || study.arms[a].side == StudySide::direct;
  }
  if (!direct) return floors;
  floors.integration = numerical_floor(context.model(), context.plan(), study.replay, 100);
  const auto level =
      std::find_if(study.levels.begin(), study.levels.end(), [](double l) { return l > 0; });
  if (level == study.levels.end()) return floors;
  const auto level_index = static_cast<std::size_t>(level - study.levels.begin());
  StudyFloors::Trials trials{*level, {}};
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    const StudyArm& arm = study.arms[a];
    if (arm.side == StudySide::direct) {
      trials.arms.emplace_back(arm.name, context.trial_floor(a, level_index, 0));
    }
  }
  floors.trials = std::move(trials);
  return floors;
}

}  // namespace gaitlab
