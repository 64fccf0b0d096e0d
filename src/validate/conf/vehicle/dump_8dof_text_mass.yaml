# READING of the 8-DOF dump truck's body mass (docs/vehicles.md): Table 2 prints
# m_v11 = 18500 kg, which with m_v12 = 500 and m_v22 = 1450 kg weighs 200.6 kN; the text says
# the truck weighs 190.8 kN, which a one-digit slip to 17500 kg reproduces (19450 kg x 9.81).
# Everything else is Table 2 as printed (conf/vehicle/dump_8dof.yaml). The parametric case
# compares both readings with Table 4 (table4.md).
defaults:
  - truck_schema
  - _self_
# Table 2 prints kN/m and kN.s/m; converted here to N/m and N.s/m.
# Gross weight from these masses: 200.6 kN; the paper's text says 190.8 kN (kept as printed).
model: truck
name: dump_8dof_text_mass
rear_axle: tandem
mass_kg:
  body: 17500        # m_v11: READING "text mass" (Table 2 prints 18500)
  front_axle: 500    # m_v12
  rear_axle: 1450    # m_v22, the tandem group
geometry_m:
  lambda_x1: 2.99    # body CG to front axle
  lambda_x2: 1.00    # body CG to tandem centre (lambda_x = 3.99)
  lambda_x3: 0.66    # tandem centre to each of its axles
  lambda_y1: 0.90
  lambda_y2: 0.90
  lambda_y3: 0.93
suspension_stiffness_N_m: {FL: 1.577e+6, FR: 1.577e+6, RL: 4.724e+6, RR: 4.724e+6}
suspension_damping_Ns_m: {FL: 11200.0, FR: 11200.0, RL: 33420.0, RR: 33420.0}
tyre_stiffness_N_m: {FL: 3.146e+6, FR: 3.146e+6, RFL: 4.724e+6, RFR: 4.724e+6, RRL: 4.724e+6, RRR: 4.724e+6}
tyre_damping_Ns_m: {FL: 13300.0, FR: 13300.0, RFL: 20000.0, RFR: 20000.0, RRL: 20000.0, RRR: 20000.0}
