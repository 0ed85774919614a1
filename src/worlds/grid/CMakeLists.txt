# Layer 3: grid worlds (MovingAI/PPM maps, exact validity, any-angle optimum, A*).
ompl_mcoa_layer(ompl_mcoa_grid
  GridMap.cpp
  GridValidity.cpp
  Optimum.cpp
  GridScenario.cpp
  PathRefiner.cpp
)
# The planner layer: the generic path tightening (planners/PathPolish.h); the image reader.
target_link_libraries(ompl_mcoa_grid PUBLIC ompl_mcoa_planners ompl_mcoa_images ompl_mcoa_optim ompl_mcoa_ompl nlohmann_json::nlohmann_json)
# Built-in maps (grid20/40/60) are read from the source tree's data/ (override: $OMPL_MCOA_DATA_DIR).
target_compile_definitions(ompl_mcoa_grid PRIVATE OMPL_MCOA_GRID_DATA_DIR="${OMPL_MCOA_DATA_DIR}")
