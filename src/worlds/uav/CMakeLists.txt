# Layer 3: the UAV world (terrain, FCL threats, J1..J4, the paper's cost).
