find_package(benchmark REQUIRED)
find_package(pagmo QUIET)  # libpagmo-dev: pagmo's PSO as the overhead yardstick, and CEC2014

# --- optimizer core overhead ---
add_executable(bench_core micro/bench_core.cpp)
target_link_libraries(bench_core PRIVATE ompl_mcoa_optim benchmark::benchmark ompl_mcoa_warnings)
if(pagmo_FOUND)
  target_link_libraries(bench_core PRIVATE Pagmo::pagmo)
  target_compile_definitions(bench_core PRIVATE OMPL_MCOA_HAVE_PAGMO=1)
  # MCOA vs COA on CEC2014 (pagmo ships the suite): raw errors to CSV, statistics in Python.
  add_executable(mcoa_cec2014 experiments/cec2014.cpp)
  target_link_libraries(mcoa_cec2014 PRIVATE ompl_mcoa_programs Pagmo::pagmo Boost::program_options ompl_mcoa_warnings)
endif()

# --- planner benchmarks and the paper's tables ---
add_executable(paper_uav experiments/paper_uav.cpp)
target_link_libraries(paper_uav PRIVATE ompl_mcoa_programs Boost::program_options ompl_mcoa_warnings)
add_executable(mcoa_benchmark experiments/mcoa_benchmark.cpp)
target_link_libraries(mcoa_benchmark PRIVATE ompl_mcoa_programs Boost::program_options nlohmann_json::nlohmann_json ompl_mcoa_warnings)

# --- optimizers on the classical test functions at a fixed N and T (core) ---
add_executable(mcoa_classic experiments/classic_functions.cpp)
target_link_libraries(mcoa_classic PRIVATE ompl_mcoa_programs ompl_mcoa_optim ompl_mcoa_warnings)

# --- the route study's seeded random block maps (core) ---
add_executable(mcoa_route_maps experiments/route_maps.cpp)
target_link_libraries(mcoa_route_maps PRIVATE ompl_mcoa_programs ompl_mcoa_grid ompl_mcoa_warnings)

# --- evaluations per optimizer under the paper's budget ---
add_executable(mcoa_count_evaluations experiments/count_evaluations.cpp)
target_link_libraries(mcoa_count_evaluations PRIVATE ompl_mcoa_optim ompl_mcoa_warnings)

# --- grid world: validity/optimum cost, default-settings ratio to the exact optimum ---
add_executable(bench_grid micro/bench_grid.cpp)
target_link_libraries(bench_grid PRIVATE ompl_mcoa_grid ompl_mcoa_planners benchmark::benchmark ompl_mcoa_warnings)

# --- this machine's roofline: peak FMA rate and memory bandwidth of one thread ---
add_executable(bench_roofline micro/bench_roofline.cpp)
target_link_libraries(bench_roofline PRIVATE benchmark::benchmark ompl_mcoa_warnings)
# GCC 12's own AVX-512 headers trip -Wuninitialized (_mm512_reduce_add_pd).
target_compile_options(bench_roofline PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized -Wno-maybe-uninitialized>)

# --- UAV world: paper cost, paper run, threat-count scaling ---
add_executable(bench_uav micro/bench_uav.cpp)
target_link_libraries(bench_uav PRIVATE ompl_mcoa_uav ompl_mcoa_optim benchmark::benchmark ompl_mcoa_warnings)

# --- planner: real overshoot past a 0.2 s deadline with population 1000 ---
add_executable(bench_planner_deadline micro/bench_planner_deadline.cpp)
target_link_libraries(bench_planner_deadline PRIVATE ompl_mcoa_grid ompl_mcoa_planners benchmark::benchmark ompl_mcoa_warnings)

# --- narrow passages: OMPL's HypercubeBenchmark problem with the project's planners (issue 13) ---
add_executable(mcoa_hypercube experiments/hypercube.cpp)
target_link_libraries(mcoa_hypercube PRIVATE ompl_mcoa_programs Boost::program_options ompl_mcoa_warnings)

# --- planner: the waypoint problem's evaluation rate, alone and in the MCOA planner (issue 26) ---
add_executable(bench_waypoint micro/bench_waypoint.cpp)
target_link_libraries(bench_waypoint PRIVATE ompl_mcoa_scenarios ompl_mcoa_planners benchmark::benchmark ompl_mcoa_warnings)
