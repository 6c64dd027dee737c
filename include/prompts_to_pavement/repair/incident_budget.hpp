#pragma once

#include "prompts_to_pavement/geometry/pose2d.hpp"

namespace p2p::repair {

/// The situation a failure belongs to: the goal, and where the car was when it failed.
struct Incident {
  geometry::Pose2D goal;
  geometry::Pose2D where;
};

struct BudgetSettings {
  /// Pipeline runs one incident may use, re-asks after a rejected verification included.
  int max_pipeline_runs = 2;
  /// Failures this close to an incident's first failure, for the same goal, belong to it.
  double incident_radius_m = 10.0;
};

/// The one attempt budget of the repair loop, in pipeline runs per incident: a car that fails
/// again a few metres on under its patch is still at the same blockage, one 100 m further on
/// meets a new one and gets the whole budget again. Not thread-safe.
class IncidentBudget {
 public:
  explicit IncidentBudget(BudgetSettings settings = {});

  /// True when `incident` belongs to the current incident.
  bool sameIncident(const Incident& incident) const;
  /// Pipeline runs `incident` would have (all of them for a new incident); changes nothing.
  int runsLeftFor(const Incident& incident) const;
  /// `incident` becomes the current one (a new incident starts with the whole budget);
  /// returns its runs left.
  int enter(const Incident& incident);
  /// The current incident used `pipeline_runs` more.
  void spend(int pipeline_runs);
  /// Pipeline runs the current incident has used.
  int spent() const { return spent_; }
  int runsLeft() const;
  /// The goal succeeded or a new goal arrived: no incident is current.
  void reset();
  const BudgetSettings& settings() const { return settings_; }

 private:
  BudgetSettings settings_;
  bool has_incident_ = false;
  Incident incident_;
  int spent_ = 0;
};

}  // namespace p2p::repair
