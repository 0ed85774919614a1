# Tests of layer apps.
