# Layer 2: OMPL planners built on the optimizer core. (Sources are added by the planner work.)
