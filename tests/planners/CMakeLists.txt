# Tests of layer planners.
