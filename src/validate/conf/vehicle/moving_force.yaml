# A constant force moving at the vehicle speed (Fryba's problem, docs/architecture.md, Verification benchmarks).
defaults:
  - moving_force_schema
  - _self_
model: moving_force
name: moving_force
force_N: 1.0e+5
