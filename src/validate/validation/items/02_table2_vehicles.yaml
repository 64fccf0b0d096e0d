# Table 2 "Properties of the vehicle systems" (Kawatani & Kim 2001), one item per model
# parameter. A cell printed as "K_v111 = K_v112" gives one item per side, both quoting the cell.
# Values and units exactly as printed (kg, kN/m, kN s/m, m); `maps_to` names the config key of
# conf/vehicle/<name>.yaml that holds the parameter in SI (advisory: the case mapping owns it).
part: Table 2 - properties of the vehicle systems
defaults:
  kind: MODEL
  role: validation
  tags: [input_parameter]
  scoring:
    rule: scalar
    tolerance:
      resolution_multiple: 0.5
      reason: >-
        half the printed step: the preset must reproduce Table 2 as printed; a deviation of
        half a printed digit is the most rounding can explain
items:
  # ---- 7 DOF (tno_7dof)
  - id: T2.7dof.m_v11
    source: {ref: Table 2, quote: '7 DOF column, m_v11: 14790 kg'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.m_v11
    value: 14790
    unit: kg
    resolution: 1
    maps_to: [vehicle.mass_kg.body]
    notes: "sprung body mass"
  - id: T2.7dof.m_v12
    source: {ref: Table 2, quote: '7 DOF column, m_v12: 650 kg'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.m_v12
    value: 650
    unit: kg
    resolution: 1
    maps_to: [vehicle.mass_kg.front_axle]
    notes: "front axle mass"
  - id: T2.7dof.m_v22
    source: {ref: Table 2, quote: '7 DOF column, m_v21: 1070 kg'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.m_v22
    value: 1070
    unit: kg
    resolution: 1
    maps_to: [vehicle.mass_kg.rear_axle]
    notes: "rear axle mass. Table 2 labels the row m_v21; Eqs. (7), (10), (12) and (19) use m_v22, so the row is read as m_v22"
  - id: T2.7dof.K_v111
    source: {ref: Table 2, quote: '7 DOF column, K_v111 = K_v112: 4760 kN/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.K_v111
    value: 4760
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.suspension_stiffness_N_m.FL]
    notes: "front suspension, left"
  - id: T2.7dof.K_v112
    source: {ref: Table 2, quote: '7 DOF column, K_v111 = K_v112: 4760 kN/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.K_v112
    value: 4760
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.suspension_stiffness_N_m.FR]
    notes: "front suspension, right"
  - id: T2.7dof.K_v211
    source: {ref: Table 2, quote: '7 DOF column, K_v211 = K_v212: 1820 kN/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.K_v211
    value: 1820
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.suspension_stiffness_N_m.RL]
    notes: "rear suspension, left"
  - id: T2.7dof.K_v212
    source: {ref: Table 2, quote: '7 DOF column, K_v211 = K_v212: 1820 kN/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.K_v212
    value: 1820
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.suspension_stiffness_N_m.RR]
    notes: "rear suspension, right"
  - id: T2.7dof.K_v121
    source: {ref: Table 2, quote: '7 DOF column, K_v121 = K_v122: 1390 kN/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.K_v121
    value: 1390
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.tyre_stiffness_N_m.FL]
    notes: "front tyre, left"
  - id: T2.7dof.K_v122
    source: {ref: Table 2, quote: '7 DOF column, K_v121 = K_v122: 1390 kN/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.K_v122
    value: 1390
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.tyre_stiffness_N_m.FR]
    notes: "front tyre, right"
  - id: T2.7dof.K_v221
    source: {ref: Table 2, quote: '7 DOF column, K_v221 = K_v222: 1170 kN/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.K_v221
    value: 1170
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.tyre_stiffness_N_m.RL]
    notes: "rear tyre, left"
  - id: T2.7dof.K_v222
    source: {ref: Table 2, quote: '7 DOF column, K_v221 = K_v222: 1170 kN/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.K_v222
    value: 1170
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.tyre_stiffness_N_m.RR]
    notes: "rear tyre, right"
  - id: T2.7dof.C_v111
    source: {ref: Table 2, quote: '7 DOF column, C_v111: 7.810 kN s/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.C_v111
    value: 7.810
    unit: kN s/m
    resolution: 0.001
    maps_to: [vehicle.suspension_damping_Ns_m.FL]
    notes: "front suspension damper, left"
  - id: T2.7dof.C_v112
    source: {ref: Table 2, quote: '7 DOF column, C_v112: 8.065 kN s/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.C_v112
    value: 8.065
    unit: kN s/m
    resolution: 0.001
    maps_to: [vehicle.suspension_damping_Ns_m.FR]
    notes: "front suspension damper, right"
  - id: T2.7dof.C_v211
    source: {ref: Table 2, quote: '7 DOF column, C_v211: 3.324 kN s/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.C_v211
    value: 3.324
    unit: kN s/m
    resolution: 0.001
    maps_to: [vehicle.suspension_damping_Ns_m.RL]
    notes: "rear suspension damper, left"
  - id: T2.7dof.C_v212
    source: {ref: Table 2, quote: '7 DOF column, C_v212: 1.649 kN s/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.C_v212
    value: 1.649
    unit: kN s/m
    resolution: 0.001
    maps_to: [vehicle.suspension_damping_Ns_m.RR]
    notes: "rear suspension damper, right"
  - id: T2.7dof.C_v121
    source: {ref: Table 2, quote: '7 DOF column, C_v121 = C_v122: - kN s/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.C_v121
    value: 0
    unit: kN s/m
    scoring:
      rule: scalar
      tolerance: {abs: 0.0, reason: "printed '-' (no tyre damping): the model must have none"}
    maps_to: [vehicle.tyre_damping_Ns_m.FL]
    notes: "front tyre damping, left; Table 2 prints '-' (read as zero tyre damping, docs/architecture.md, Models)"
  - id: T2.7dof.C_v122
    source: {ref: Table 2, quote: '7 DOF column, C_v121 = C_v122: - kN s/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.C_v122
    value: 0
    unit: kN s/m
    scoring:
      rule: scalar
      tolerance: {abs: 0.0, reason: "printed '-' (no tyre damping): the model must have none"}
    maps_to: [vehicle.tyre_damping_Ns_m.FR]
    notes: "front tyre damping, right; Table 2 prints '-' (read as zero tyre damping, docs/architecture.md, Models)"
  - id: T2.7dof.C_v221
    source: {ref: Table 2, quote: '7 DOF column, C_v221 = C_v222 = C_v321 = C_v322: - kN s/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.C_v221
    value: 0
    unit: kN s/m
    scoring:
      rule: scalar
      tolerance: {abs: 0.0, reason: "printed '-' (no tyre damping): the model must have none"}
    maps_to: [vehicle.tyre_damping_Ns_m.RL]
    notes: "rear tyre damping, left; Table 2 prints '-' (read as zero tyre damping, docs/architecture.md, Models)"
  - id: T2.7dof.C_v222
    source: {ref: Table 2, quote: '7 DOF column, C_v221 = C_v222 = C_v321 = C_v322: - kN s/m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.C_v222
    value: 0
    unit: kN s/m
    scoring:
      rule: scalar
      tolerance: {abs: 0.0, reason: "printed '-' (no tyre damping): the model must have none"}
    maps_to: [vehicle.tyre_damping_Ns_m.RR]
    notes: "rear tyre damping, right; Table 2 prints '-' (read as zero tyre damping, docs/architecture.md, Models)"
  - id: T2.7dof.lambda_x
    source: {ref: Table 2, quote: '7 DOF column, lambda_x: 6.20 m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.lambda_x
    value: 6.20
    unit: m
    resolution: 0.01
    maps_to: ["derived: vehicle.geometry_m.lambda_x1 + vehicle.geometry_m.lambda_x2"]
    notes: "axle spacing; printed separately but equal to lambda_x1 + lambda_x2 (3.94 + 2.26)"
  - id: T2.7dof.lambda_x1
    source: {ref: Table 2, quote: '7 DOF column, lambda_x1: 3.94 m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.lambda_x1
    value: 3.94
    unit: m
    resolution: 0.01
    maps_to: [vehicle.geometry_m.lambda_x1]
    notes: "body CG to front axle"
  - id: T2.7dof.lambda_x2
    source: {ref: Table 2, quote: '7 DOF column, lambda_x2: 2.26 m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.lambda_x2
    value: 2.26
    unit: m
    resolution: 0.01
    maps_to: [vehicle.geometry_m.lambda_x2]
    notes: "body CG to rear axle"
  - id: T2.7dof.lambda_y1
    source: {ref: Table 2, quote: '7 DOF column, lambda_y1: 1.04 m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.lambda_y1
    value: 1.04
    unit: m
    resolution: 0.01
    maps_to: [vehicle.geometry_m.lambda_y1]
    notes: "half track of the body's suspension points"
  - id: T2.7dof.lambda_y2
    source: {ref: Table 2, quote: '7 DOF column, lambda_y2: 1.04 m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.lambda_y2
    value: 1.04
    unit: m
    resolution: 0.01
    maps_to: [vehicle.geometry_m.lambda_y2]
    notes: "half track, front axle"
  - id: T2.7dof.lambda_y3
    source: {ref: Table 2, quote: '7 DOF column, lambda_y3: 0.96 m'}
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_param.lambda_y3
    value: 0.96
    unit: m
    resolution: 0.01
    maps_to: [vehicle.geometry_m.lambda_y3]
    notes: "half track, rear axle"
  # ---- 8 DOF (dump_8dof)
  - id: T2.8dof.m_v11
    source: {ref: Table 2, quote: '8 DOF column, m_v11: 18500 kg'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.m_v11
    value: 18500
    unit: kg
    resolution: 1
    maps_to: [vehicle.mass_kg.body]
    notes: "sprung body mass"
  - id: T2.8dof.m_v12
    source: {ref: Table 2, quote: '8 DOF column, m_v12: 500 kg'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.m_v12
    value: 500
    unit: kg
    resolution: 1
    maps_to: [vehicle.mass_kg.front_axle]
    notes: "front axle mass"
  - id: T2.8dof.m_v22
    source: {ref: Table 2, quote: '8 DOF column, m_v21: 1450 kg'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.m_v22
    value: 1450
    unit: kg
    resolution: 1
    maps_to: [vehicle.mass_kg.rear_axle]
    notes: "rear tandem mass. Table 2 labels the row m_v21; Eqs. (7), (10), (12) and (19) use m_v22, so the row is read as m_v22"
  - id: T2.8dof.K_v111
    source: {ref: Table 2, quote: '8 DOF column, K_v111 = K_v112: 1577 kN/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.K_v111
    value: 1577
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.suspension_stiffness_N_m.FL]
    notes: "front suspension, left"
  - id: T2.8dof.K_v112
    source: {ref: Table 2, quote: '8 DOF column, K_v111 = K_v112: 1577 kN/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.K_v112
    value: 1577
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.suspension_stiffness_N_m.FR]
    notes: "front suspension, right"
  - id: T2.8dof.K_v211
    source: {ref: Table 2, quote: '8 DOF column, K_v211 = K_v212: 4724 kN/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.K_v211
    value: 4724
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.suspension_stiffness_N_m.RL]
    notes: "rear suspension, left"
  - id: T2.8dof.K_v212
    source: {ref: Table 2, quote: '8 DOF column, K_v211 = K_v212: 4724 kN/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.K_v212
    value: 4724
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.suspension_stiffness_N_m.RR]
    notes: "rear suspension, right"
  - id: T2.8dof.K_v121
    source: {ref: Table 2, quote: '8 DOF column, K_v121 = K_v122: 3146 kN/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.K_v121
    value: 3146
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.tyre_stiffness_N_m.FL]
    notes: "front tyre, left"
  - id: T2.8dof.K_v122
    source: {ref: Table 2, quote: '8 DOF column, K_v121 = K_v122: 3146 kN/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.K_v122
    value: 3146
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.tyre_stiffness_N_m.FR]
    notes: "front tyre, right"
  - id: T2.8dof.K_v221
    source: {ref: Table 2, quote: '8 DOF column, K_v221 = K_v222: 4724 kN/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.K_v221
    value: 4724
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.tyre_stiffness_N_m.RFL]
    notes: "rear tandem front tyre, left"
  - id: T2.8dof.K_v222
    source: {ref: Table 2, quote: '8 DOF column, K_v221 = K_v222: 4724 kN/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.K_v222
    value: 4724
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.tyre_stiffness_N_m.RFR]
    notes: "rear tandem front tyre, right"
  - id: T2.8dof.K_v321
    source: {ref: Table 2, quote: '8 DOF column, K_v321 = K_v322: 4724 kN/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.K_v321
    value: 4724
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.tyre_stiffness_N_m.RRL]
    notes: "rear tandem rear tyre, left"
  - id: T2.8dof.K_v322
    source: {ref: Table 2, quote: '8 DOF column, K_v321 = K_v322: 4724 kN/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.K_v322
    value: 4724
    unit: kN/m
    resolution: 1
    maps_to: [vehicle.tyre_stiffness_N_m.RRR]
    notes: "rear tandem rear tyre, right"
  - id: T2.8dof.C_v111
    source: {ref: Table 2, quote: '8 DOF column, C_v111: 11.20 kN s/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.C_v111
    value: 11.20
    unit: kN s/m
    resolution: 0.01
    maps_to: [vehicle.suspension_damping_Ns_m.FL]
    notes: "front suspension damper, left"
  - id: T2.8dof.C_v112
    source: {ref: Table 2, quote: '8 DOF column, C_v112: 11.20 kN s/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.C_v112
    value: 11.20
    unit: kN s/m
    resolution: 0.01
    maps_to: [vehicle.suspension_damping_Ns_m.FR]
    notes: "front suspension damper, right"
  - id: T2.8dof.C_v211
    source: {ref: Table 2, quote: '8 DOF column, C_v211: 33.42 kN s/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.C_v211
    value: 33.42
    unit: kN s/m
    resolution: 0.01
    maps_to: [vehicle.suspension_damping_Ns_m.RL]
    notes: "rear suspension damper, left"
  - id: T2.8dof.C_v212
    source: {ref: Table 2, quote: '8 DOF column, C_v212: 33.42 kN s/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.C_v212
    value: 33.42
    unit: kN s/m
    resolution: 0.01
    maps_to: [vehicle.suspension_damping_Ns_m.RR]
    notes: "rear suspension damper, right"
  - id: T2.8dof.C_v121
    source: {ref: Table 2, quote: '8 DOF column, C_v121 = C_v122: 13.30 kN s/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.C_v121
    value: 13.30
    unit: kN s/m
    resolution: 0.01
    maps_to: [vehicle.tyre_damping_Ns_m.FL]
    notes: "front tyre damping, left"
  - id: T2.8dof.C_v122
    source: {ref: Table 2, quote: '8 DOF column, C_v121 = C_v122: 13.30 kN s/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.C_v122
    value: 13.30
    unit: kN s/m
    resolution: 0.01
    maps_to: [vehicle.tyre_damping_Ns_m.FR]
    notes: "front tyre damping, right"
  - id: T2.8dof.C_v221
    source: {ref: Table 2, quote: '8 DOF column, C_v221 = C_v222 = C_v321 = C_v322: 20.00 kN s/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.C_v221
    value: 20.00
    unit: kN s/m
    resolution: 0.01
    maps_to: [vehicle.tyre_damping_Ns_m.RFL]
    notes: "rear tandem front tyre damping, left"
  - id: T2.8dof.C_v222
    source: {ref: Table 2, quote: '8 DOF column, C_v221 = C_v222 = C_v321 = C_v322: 20.00 kN s/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.C_v222
    value: 20.00
    unit: kN s/m
    resolution: 0.01
    maps_to: [vehicle.tyre_damping_Ns_m.RFR]
    notes: "rear tandem front tyre damping, right"
  - id: T2.8dof.C_v321
    source: {ref: Table 2, quote: '8 DOF column, C_v221 = C_v222 = C_v321 = C_v322: 20.00 kN s/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.C_v321
    value: 20.00
    unit: kN s/m
    resolution: 0.01
    maps_to: [vehicle.tyre_damping_Ns_m.RRL]
    notes: "rear tandem rear tyre damping, left"
  - id: T2.8dof.C_v322
    source: {ref: Table 2, quote: '8 DOF column, C_v221 = C_v222 = C_v321 = C_v322: 20.00 kN s/m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.C_v322
    value: 20.00
    unit: kN s/m
    resolution: 0.01
    maps_to: [vehicle.tyre_damping_Ns_m.RRR]
    notes: "rear tandem rear tyre damping, right"
  - id: T2.8dof.lambda_x
    source: {ref: Table 2, quote: '8 DOF column, lambda_x: 3.99 m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.lambda_x
    value: 3.99
    unit: m
    resolution: 0.01
    maps_to: ["derived: vehicle.geometry_m.lambda_x1 + vehicle.geometry_m.lambda_x2"]
    notes: "front axle to tandem centre; printed separately but equal to lambda_x1 + lambda_x2 (2.99 + 1.00)"
  - id: T2.8dof.lambda_x1
    source: {ref: Table 2, quote: '8 DOF column, lambda_x1: 2.99 m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.lambda_x1
    value: 2.99
    unit: m
    resolution: 0.01
    maps_to: [vehicle.geometry_m.lambda_x1]
    notes: "body CG to front axle"
  - id: T2.8dof.lambda_x2
    source: {ref: Table 2, quote: '8 DOF column, lambda_x2: 1.00 m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.lambda_x2
    value: 1.00
    unit: m
    resolution: 0.01
    maps_to: [vehicle.geometry_m.lambda_x2]
    notes: "body CG to tandem centre"
  - id: T2.8dof.lambda_x3
    source: {ref: Table 2, quote: '8 DOF column, lambda_x3: 0.66 m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.lambda_x3
    value: 0.66
    unit: m
    resolution: 0.01
    maps_to: [vehicle.geometry_m.lambda_x3]
    notes: "tandem centre to each tandem axle"
  - id: T2.8dof.lambda_y1
    source: {ref: Table 2, quote: '8 DOF column, lambda_y1: 0.90 m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.lambda_y1
    value: 0.90
    unit: m
    resolution: 0.01
    maps_to: [vehicle.geometry_m.lambda_y1]
    notes: "half track of the body's suspension points"
  - id: T2.8dof.lambda_y2
    source: {ref: Table 2, quote: '8 DOF column, lambda_y2: 0.90 m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.lambda_y2
    value: 0.90
    unit: m
    resolution: 0.01
    maps_to: [vehicle.geometry_m.lambda_y2]
    notes: "half track, front axle"
  - id: T2.8dof.lambda_y3
    source: {ref: Table 2, quote: '8 DOF column, lambda_y3: 0.93 m'}
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_param.lambda_y3
    value: 0.93
    unit: m
    resolution: 0.01
    maps_to: [vehicle.geometry_m.lambda_y3]
    notes: "half track, rear tandem"
