# An example UAV mission over a height-map image (data/worlds/ridges.pgm, 128 x 128 pixels,
# grey 0..255): a ridge to cross and a hill, with a few threats, some of finite height.
# Format: docs/uav.md.
name: ridges-uav
bounds: {x: [0, 2000], y: [0, 2000]}
terrain:
  type: image
  file: ridges.pgm      # relative to this file; top image row = largest y
  scale: 400            # brightest pixel = 400 map units high
threats:
  - {x: 600, y: 1200, radius: 80}
  - {x: 1000, y: 900, radius: 120}
  - {x: 1300, y: 1500, radius: 90, z: [0, 350]}   # a threat you can overfly above 350
  - {x: 1700, y: 600, radius: 100}
start: [100, 200, 60]
goal: [1900, 1800, 120]
altitude: {min: 80, max: 250}
drone_radius: 2
weights: {length: 5, threat: 1, altitude: 10, smoothness: 1}
