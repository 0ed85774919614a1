ompl_mcoa_test(test_optim_core test_core.cpp LIBS ompl_mcoa_optim)
ompl_mcoa_test(test_optim_crayfish test_crayfish.cpp LIBS ompl_mcoa_optim)
ompl_mcoa_test(test_optim_algorithms test_algorithms.cpp LIBS ompl_mcoa_optim)
ompl_mcoa_test(test_optim_params test_params.cpp LIBS ompl_mcoa_optim)
ompl_mcoa_test(test_optim_random_search test_random_search.cpp LIBS ompl_mcoa_optim)
ompl_mcoa_test(test_optim_restarts test_restarts.cpp LIBS ompl_mcoa_optim)
# The pagmo adapter against pagmo itself (links pagmo for the "pagmo alone" runs).
ompl_mcoa_test(test_optim_pagmo test_pagmo.cpp LIBS ompl_mcoa_optim Pagmo::pagmo)
ompl_mcoa_test(test_optim_stomp test_stomp.cpp LIBS ompl_mcoa_optim)
