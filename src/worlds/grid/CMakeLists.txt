# Layer 3: grid worlds (MovingAI/PPM maps, exact validity, any-angle optimum, A*).
