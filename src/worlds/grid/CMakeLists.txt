# Layer 3: grid worlds (MovingAI/PPM maps, exact validity, any-angle optimum, A*).
ompl_mcoa_layer(ompl_mcoa_grid
  GridMap.cpp
  GridValidity.cpp
  Optimum.cpp
)
target_link_libraries(ompl_mcoa_grid PUBLIC ompl_mcoa_ompl)
