# Layer 2: OMPL planners built on the optimizer core.
ompl_mcoa_layer(ompl_mcoa_planners
  StateEncoder.cpp
  WaypointProblem.cpp
  PathPolish.cpp
  OmplPlanners.cpp
  SerialPRMstar.cpp
  CoPlanners.cpp
  CountedChecks.cpp
  WarmStart.cpp
  MetaheuristicPlanner.cpp
  PlannerFactory.cpp
  ValidatedParam.cpp
)
target_link_libraries(ompl_mcoa_planners PUBLIC ompl_mcoa_optim ompl_mcoa_ompl)
