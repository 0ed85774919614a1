bounds: {x: [0, 100], y: [0, 100]}
terrain: {type: flat, height: 5}
threats:
  - {x: 50, y: 50, radius: 10}
start: [5, 5, 20]
goal: [95, 95, 20]
altitude: {min: 10, max: 30}
drone_radius: 1
