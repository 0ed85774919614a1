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
  BestPath.cpp
  ThrottledTermination.cpp
  pipeline/WaypointSearch.cpp
  pipeline/Refinement.cpp
  pipeline/PlannerRunner.cpp
  pipeline/FirstPath.cpp
  pipeline/Rescue.cpp
  pipeline/Routes.cpp
  pipeline/Search.cpp
  pipeline/CoPlannerStage.cpp
  pipeline/Endpoints.cpp
  MetaheuristicPlanner.cpp
  PortfolioPlanner.cpp
  PlannerFactory.cpp
  ValidatedParam.cpp
)
target_link_libraries(ompl_mcoa_planners PUBLIC ompl_mcoa_optim ompl_mcoa_ompl)
