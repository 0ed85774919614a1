# Layer 3: the UAV world (terrain, FCL threats, J1..J4, the paper's cost).
find_package(yaml-cpp REQUIRED)   # libyaml-cpp-dev: world files (line numbers in errors)

ompl_mcoa_layer(ompl_mcoa_uav
  Terrain.cpp
  World.cpp
  PaperCost.cpp
  Threats.cpp
  UavProblem.cpp
  WorldFile.cpp
  UavScenario.cpp
)
target_link_libraries(ompl_mcoa_uav PUBLIC ompl_mcoa_planners ompl_mcoa_optim ompl_mcoa_ompl fcl Eigen3::Eigen nlohmann_json::nlohmann_json
                      ompl_mcoa_images PRIVATE yaml-cpp)
