"""install.python_module: the package installed into a scratch prefix imports from there and runs;
the prefix cmake --install uses by default (/usr/local) puts it where the interpreter looks.
Arguments: PREFIX DEFAULT_PREFIX SITE (the site directory relative to a prefix)."""
import os
import sys

import ompl_mcoa as om

prefix, default_prefix, site = sys.argv[1:4]
assert om.__file__.startswith(os.path.join(prefix, site)), om.__file__
r = om.minimize(om.test_problem("sphere", 4, -5.0, 5.0), iterations=20, seed=2)
assert r.evaluations > 0 and r.fun < 25, r
default = os.path.join(default_prefix, site)
print("imported", om.__file__, "; default site", default, "on sys.path:", default in sys.path)
if default_prefix == "/usr/local" and default not in sys.path:
    sys.exit(f"{default} is not on the interpreter's sys.path {sys.path}")
