# The paper's UAV world (paper-uav.yaml) with limits that bind: a fixed-wing UAV's minimum
# turning radius and climb angle as whole-path terms (docs/objectives.md), soft. The paper's
# J4 (turns and climb changes beyond 45 degrees, weight 1) is replaced by them: at 45 degrees
# no path of MCOA or Informed RRT* has a J4 above 0 (issue 25).
#
# Limits (chosen for the vehicle, before any result): radius 100 m, a small fixed-wing at about
# 22 m/s banking 30 degrees (v^2 / (g tan 30) = 85 m, rounded up); climb angle 15 degrees, about
# the best climb of such a vehicle. The curvature is measured in the horizontal plane over a
# window of radius / 4 = 25 m (docs/objectives.md).
# Weights (the field's rule: each soft term a fifth of the base cost on a reference path, so
# together 0.4 of it, between a tenth and a half): the reference is OMPL's Informed RRT*
# on the base objective (J1..J3), seed 1, 5 s, its path as returned:
#   mcoa_plan --scenario uav --planner InformedRRTstar --time 5 --seed 1 \
#     --objective "curvature/radius=100/horizontal/weight=1+climb/limit=15/weight=1"
# gave base cost 6040, curvature 1.414, climb 65.1 (2026-12-24, the 2-core EPYC VM), so
# curvature weight 0.2 x 6040 / 1.414 = 854 -> 850, climb weight 0.2 x 6040 / 65.1 = 18.6 -> 18.5.
name: uav-limits

# Map limits in x and y (map units; the reference's xmin..xmax, ymin..ymax).
bounds:
  x: [1, 1000]
  y: [1, 1000]

# H = scale * |peaks| on Octave's 1000 x 1000 grid over [-3, 3]^2, H(row = y, col = x) at
# integer map coordinates 1..1000.
terrain:
  type: peaks
  scale: 30

# Vertical cylinders (x, y, radius); no z range = infinite height, as in the paper.
# Threat 9 has radius 50 in the code (the paper's table prints 90).
threats:
  - {x: 400, y: 500, radius: 30}
  - {x: 700, y: 150, radius: 50}
  - {x: 550, y: 450, radius: 40}
  - {x: 350, y: 100, radius: 50}
  - {x: 400, y: 650, radius: 30}
  - {x: 800, y: 800, radius: 30}
  - {x: 750, y: 350, radius: 70}
  - {x: 150, y: 350, radius: 60}
  - {x: 920, y: 600, radius: 50}
  - {x: 920, y: 200, radius: 50}

# z of start and goal is the altitude above the terrain. The paper's text says (150, 150, 50);
# the code and its figures use (50, 150, 50).
start: [50, 150, 50]
goal: [900, 720, 150]

# Flight altitude band above the terrain (zmin, zmax); J3 penalises |z - (min + max)/2|.
altitude: {min: 100, max: 200}

# "drone size": threats count as colliding inside R + drone_radius.
drone_radius: 1
# Danger band beyond R + drone_radius (10 x drone size in the code).
danger_margin: 10
# OMPL validity: at least this far above the terrain.
terrain_clearance: 1

# cost = 5*J1 + 1*J2 + 10*J3 (the paper's weights; J4 replaced by the path terms below).
weights: {length: 5, threat: 1, altitude: 10, smoothness: 0}
# The reference's finite "infinite" cost of one threat collision.
j_inf: 1.0e7

# The paper's own encoding: 8 free waypoints per UAV, 5 UAVs optimised jointly.
paper_cost: {waypoints: 8, uavs: 5}

# The vehicle limits as soft terms (docs/objectives.md).
path_objective: "curvature/radius=100/horizontal/weight=850+climb/limit=15/weight=18.5"
