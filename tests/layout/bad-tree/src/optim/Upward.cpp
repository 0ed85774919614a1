#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include <ompl/base/State.h>
