# Layer 1: the optimizer core. No OMPL, no FCL: this target does not see their headers.
ompl_mcoa_layer(ompl_mcoa_optim
  Problem.cpp
  Rng.cpp
  Params.cpp
  Evaluator.cpp
  Algorithm.cpp
  Population.cpp
  SubBox.cpp
  Restarts.cpp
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
  algorithms/Pagmo.cpp
  algorithms/STOMP.cpp
  algorithms/RandomSearch.cpp
)
# pagmo2 (libpagmo-dev): CMA-ES, xNES and SaDE behind algorithms/Pagmo.h, whose header does not
# include pagmo's (hence PRIVATE; a static library still passes the link on to its users).
target_link_libraries(ompl_mcoa_optim PUBLIC Threads::Threads PRIVATE Pagmo::pagmo)
