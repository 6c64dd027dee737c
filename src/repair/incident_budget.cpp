#include "prompts_to_pavement/repair/incident_budget.hpp"

#include <algorithm>

namespace p2p::repair {
namespace {

/// Goals closer than this are the same goal (a re-sent one included).
constexpr double kSameGoal_m = 0.5;

}  // namespace

IncidentBudget::IncidentBudget(BudgetSettings settings) : settings_(settings) {}

bool IncidentBudget::sameIncident(const Incident& incident) const {
  return has_incident_ && geometry::planarDistance(incident_.goal, incident.goal) < kSameGoal_m &&
         geometry::planarDistance(incident_.where, incident.where) <= settings_.incident_radius_m;
}

int IncidentBudget::runsLeftFor(const Incident& incident) const {
  return sameIncident(incident) ? runsLeft() : settings_.max_pipeline_runs;
}

int IncidentBudget::enter(const Incident& incident) {
  if (!sameIncident(incident)) {
    has_incident_ = true;
    incident_ = incident;
    spent_ = 0;
  }
  return runsLeft();
}

void IncidentBudget::spend(int pipeline_runs) {
  spent_ += pipeline_runs;
}

int IncidentBudget::runsLeft() const {
  return std::max(0, settings_.max_pipeline_runs - spent_);
}

void IncidentBudget::reset() {
  has_incident_ = false;
  spent_ = 0;
}

}  // namespace p2p::repair
