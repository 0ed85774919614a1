# Layer 1: the optimizer core. No OMPL, no FCL: this target does not see their headers.
ompl_mcoa_layer(ompl_mcoa_optim
  Problem.cpp
  Rng.cpp
  Turns.cpp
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
# Every clone of the turn polynomials does the same operations: no fused multiply-adds, so the
# AVX-512, AVX2 and baseline builds give the same bits (Turns.h).
set_source_files_properties(Turns.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
