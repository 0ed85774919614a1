# Benchmark pipeline tests (issue 7): shards merged = single process, the logs' format, error
# paths, and a --quick run of benchmark/run-all.sh so the whole pipeline cannot rot. Not
# GoogleTest: they drive the benchmark programs and the Python scripts end to end.
if(OMPL_MCOA_BUILD_BENCHMARKS)
  add_test(NAME benchmark.shards_equal_single
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_shards.py
                   $<TARGET_FILE:mcoa_benchmark> $<TARGET_FILE:paper_uav> ${CMAKE_CURRENT_BINARY_DIR}/shards)
  add_test(NAME benchmark.run_all_quick
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_quick.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/quick)
  set_tests_properties(benchmark.shards_equal_single benchmark.run_all_quick PROPERTIES TIMEOUT 300)
  # mcoa_hypercube (narrow passages, issue 13): one 0.5 s run of MCOA and PRM in 4-D, the log,
  # table and database checked for structure, bad input for exit code 2 (a few seconds).
  add_test(NAME benchmark.hypercube_smoke
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_hypercube.py
                   $<TARGET_FILE:mcoa_hypercube> ${CMAKE_CURRENT_BINARY_DIR}/hypercube)
  set_tests_properties(benchmark.hypercube_smoke PROPERTIES TIMEOUT 120)
  # The logs' "OMPL version" line must name the OMPL this build linked (1.5.2 or 2.0.2).
  set_tests_properties(benchmark.shards_equal_single benchmark.hypercube_smoke
                       PROPERTIES ENVIRONMENT "OMPL_MCOA_OMPL_VERSION=${OMPL_MCOA_OMPL_VERSION}")
  # The route study of issue 13, small (benchmark/experiments/route-study.sh --quick, about 20 s).
  add_test(NAME benchmark.route_study_quick
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_route_quick.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/route-quick)
  set_tests_properties(benchmark.route_study_quick PROPERTIES TIMEOUT 300)
  # The path-objective study of issue 25, small (objective-study.sh --quick, about 20 s).
  add_test(NAME benchmark.objective_study_quick
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_objective_quick.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/objective-quick)
  set_tests_properties(benchmark.objective_study_quick PROPERTIES TIMEOUT 300)
  # The study scripts' bad arguments: exit 2, the option named, nothing written (about 1 s).
  add_test(NAME benchmark.study_args
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_study_args.py ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/study-args)
  set_tests_properties(benchmark.study_args PROPERTIES TIMEOUT 120)
  # benchmark/analysis/paired_logs.py on two worlds' logs of MCOA and the null optimizer (about 3 s).
  add_test(NAME benchmark.paired_logs
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_paired_logs.py
                   $<TARGET_FILE:mcoa_benchmark> ${CMAKE_CURRENT_BINARY_DIR}/paired-logs)
  set_tests_properties(benchmark.paired_logs PROPERTIES TIMEOUT 120)
  # benchmark/cluster/ on a private one-node Slurm cluster the test starts and stops itself
  # (slurm_cluster.py; skipped when not root). Select them with `ctest -L slurm`. An array =
  # a single process (about 16 s); a task killed by scancel and one failed at start, then
  # submit.sh --resume = a single process (about 25 s). One cluster at a time (RESOURCE_LOCK).
  add_test(NAME benchmark.slurm_array_equals_single
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.py
                   $<TARGET_FILE:mcoa_benchmark> ${CMAKE_CURRENT_BINARY_DIR}/slurm)
  add_test(NAME benchmark.slurm_faults_resume
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_faults.py
                   $<TARGET_FILE:mcoa_benchmark> ${CMAKE_CURRENT_BINARY_DIR}/slurm-faults)
  set_tests_properties(benchmark.slurm_array_equals_single benchmark.slurm_faults_resume PROPERTIES
                       TIMEOUT 300 LABELS slurm SKIP_RETURN_CODE 77 RESOURCE_LOCK slurm_cluster)
  # Issue 28 without Slurm: SIGTERM/SIGINT keep the finished runs and a shard resumed from its
  # log runs only the rest (about 20 s); merge_logs.py refuses a partial merge unless asked,
  # and the cluster scripts' bad input (about 4 s).
  add_test(NAME benchmark.interrupt_resume
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_interrupt.py
                   $<TARGET_FILE:mcoa_benchmark> ${CMAKE_CURRENT_BINARY_DIR}/interrupt)
  add_test(NAME benchmark.merge_refuses_partial
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_merge_checks.py
                   $<TARGET_FILE:mcoa_benchmark> ${CMAKE_CURRENT_BINARY_DIR}/merge-checks)
  set_tests_properties(benchmark.interrupt_resume benchmark.merge_refuses_partial PROPERTIES TIMEOUT 120)
endif()
