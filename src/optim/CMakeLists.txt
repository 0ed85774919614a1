# Layer 1: the optimizer core. No OMPL, no FCL: this target does not see their headers.
ompl_mcoa_layer(ompl_mcoa_optim
  Problem.cpp
  Rng.cpp
  Params.cpp
  Evaluator.cpp
  Algorithm.cpp
  Population.cpp
  Registry.cpp
  TestFunctions.cpp
  algorithms/MCOA.cpp
  algorithms/COA.cpp
  algorithms/DBO.cpp
  algorithms/WOA.cpp
  algorithms/NRBO.cpp
  algorithms/LEA.cpp
  algorithms/HLOA.cpp
  algorithms/HEOA.cpp
  algorithms/GOOSE.cpp
  algorithms/CPO.cpp
  algorithms/GWO.cpp
  algorithms/BKA.cpp
  algorithms/PSO.cpp
  algorithms/DE.cpp
  algorithms/RandomSearch.cpp
)
target_link_libraries(ompl_mcoa_optim PUBLIC Threads::Threads)
