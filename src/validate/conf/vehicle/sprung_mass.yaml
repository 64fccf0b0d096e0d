# Single sprung mass: VBI-2D's verification vehicle (docs/architecture.md, Verification benchmarks).
defaults:
  - sprung_mass_schema
  - _self_
model: sprung_mass
name: sprung_mass
mass_kg: 5750.0
stiffness_N_m: 1.595e+6
damping_Ns_m: 0.0
