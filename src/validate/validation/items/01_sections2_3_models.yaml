# Sections 2-3 of Kawatani & Kim (2001): the numbers that describe the models (vehicle DOF and
# axle counts, gross weights, axle spacings, bridge spans and frequencies) and the roughness
# classification of the two measured road profiles.
part: Sections 2-3 - vehicle, bridge and road models
defaults:
  role: validation
items:
  # ------------------------------------------------------------------ vehicles
  - id: S2.8dof.n_dof
    source: {ref: Section 2, quote: "The idealized vehicle model of a heavy dump truck with one front and two rear axles is a system with 8 degrees of freedom (8 DOF)"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_n_dof
    value: 8
    unit: "1"
    scoring: {rule: scalar, tolerance: {abs: 0.0, reason: "a count: exact"}}
    notes: "DOFs Z11, Z12, Z22, theta_x11, theta_x12, theta_x22, theta_y11, theta_y22 (docs/architecture.md, Conventions: bounce, front_hop, rear_hop, roll, front_tramp, rear_tramp, pitch, rear_windup)."
  - id: S2.8dof.n_axles
    source: {ref: Section 2, quote: "heavy dump truck with one front and two rear axles"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_n_axles
    value: 3
    unit: "1"
    scoring: {rule: scalar, tolerance: {abs: 0.0, reason: "a count: exact"}}
    notes: "the two rear axles form one tandem group (Z22, theta_x22, theta_y22); six wheels FL FR RFL RFR RRL RRR."
  - id: S2.7dof.n_dof
    source: {ref: Section 2, quote: "By neglecting the Eq. (11) and elements related to theta_y22 ... the derived equations of motion can be applied to 7 DOF vehicle system"}
    kind: MODEL
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_n_dof
    value: 7
    unit: "1"
    scoring: {rule: scalar, tolerance: {abs: 0.0, reason: "a count: exact"}}
    notes: >-
      The paper says "neglecting the Eq. (11)", but Eq. (11) is the body pitch equation and
      Eq. (12) the windup equation; dropping theta_y22 (windup) means dropping Eq. (12). Read as
      a typo for Eq. (12): the 7-DOF model keeps body pitch (Table 4 lists 7-DOF pitching).
  - id: S3.7dof.gross_weight_kN
    source: {ref: Section 3, quote: "7 DOF model with gross weight of 161.8 kN and axle spacing of 6.2 m"}
    kind: MODEL
    conditions: {study: model, vehicle: tno_7dof}
    quantity: static_kN.total
    value: 161.8
    unit: kN
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.002
        reason: >-
          printed to 0.1 kN (0.03 %); the paper's g is not printed, and g = 9.80 to 9.81 m/s^2
          moves Table 2's 16510 kg between 161.80 and 161.96 kN (0.1 %); 0.2 % covers both
    notes: >-
      Table 2's masses sum to 14790 + 650 + 1070 = 16510 kg: 161.80 kN with g = 9.80 m/s^2,
      161.91 kN with 9.80665, 161.96 kN with 9.81 (docs/architecture.md, Models, quotes 161.96 vs 161.8).
      The printed value is exactly the g = 9.80 figure, so this difference is the paper's g,
      not a mass discrepancy.
  - id: S3.8dof.gross_weight_kN
    source: {ref: Section 3, quote: "8 DOF model with gross weight of 190.8 kN and axle spacing of 3.99 m"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: static_kN.total
    value: 190.8
    unit: kN
    resolution: 0.1
    tags: [known_inconsistency]
    scoring:
      rule: scalar
      tolerance:
        rel: 0.002
        reason: "as for the 7-DOF gross weight: print resolution plus the g ambiguity (9.80-9.81 m/s^2)"
    notes: >-
      KNOWN INCONSISTENCY (docs/architecture.md, Models), kept as printed and expected to score 0 with the
      Table 2 masses: 18500 + 500 + 1450 = 20450 kg gives 200.4 kN (g 9.80) to 200.6 kN (g 9.81),
      5 % above 190.8 kN. Arithmetic only, not a resolution: 190.8 kN = 19450 kg x 9.81 m/s^2,
      i.e. Table 2's total less exactly 1000 kg (as if m_v22 were 450 kg), while the 7-DOF
      figure needs g = 9.80. The paper gives no way to decide; never adjust the masses to fit.
  - id: S3.7dof.axle_spacing_m
    source: {ref: "Section 3; Section 5.2", quote: "7 DOF model with gross weight of 161.8 kN and axle spacing of 6.2 m ... (7 DOF vehicle system, lambda_x = 6.2 m)"}
    kind: MODEL
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_axle_spacing_m
    value: 6.2
    unit: m
    resolution: 0.1
    scoring: {rule: scalar, tolerance: {resolution_multiple: 0.5, reason: "half the printed step (0.05 m)"}}
    maps_to: ["derived: vehicle.geometry_m.lambda_x1 + vehicle.geometry_m.lambda_x2"]
    notes: "consistent with Table 2: lambda_x = 6.20 = 3.94 + 2.26 m. Restated in Section 5.2."
  - id: S3.8dof.axle_spacing_m
    source: {ref: "Section 3; Section 5.2", quote: "8 DOF model with gross weight of 190.8 kN and axle spacing of 3.99 m ... (8 DOF vehicle system, lambda_x = 3.99 m)"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_axle_spacing_m
    value: 3.99
    unit: m
    resolution: 0.01
    scoring: {rule: scalar, tolerance: {resolution_multiple: 0.5, reason: "half the printed step (0.005 m)"}}
    maps_to: ["derived: vehicle.geometry_m.lambda_x1 + vehicle.geometry_m.lambda_x2"]
    notes: "front axle to the tandem centre: Table 2 lambda_x = 3.99 = 2.99 + 1.00 m; each tandem axle is lambda_x3 = 0.66 m from the centre. Restated in Section 5.2."
  # ------------------------------------------------------------------ bridges
  - id: S3.umeda_steel_40m.span_m
    source: {ref: Section 3, quote: "A steel plate girder bridge designated as medium span bridge with span length of 40.4 m"}
    kind: MODEL
    conditions: {study: model, bridge: umeda_steel_40m}
    quantity: bridge_span_m
    value: 40.4
    unit: m
    resolution: 0.1
    tags: [input_parameter]
    scoring: {rule: scalar, tolerance: {resolution_multiple: 0.5, reason: "half the printed step (0.05 m): the preset's span is an input"}}
    maps_to: [bridge.span_m]
    notes: "the Umeda Entrance Bridge of the 8-DOF test (Section 4). Its span is also the running distance of the 'M' cases (e.g. 8UMRRL-B)."
  - id: S3.pc_18m.span_m
    source: {ref: Section 3, quote: "prestressed concrete bridge designated as short span bridge with span length of 18.8 m"}
    kind: MODEL
    conditions: {study: model, bridge: pc_18m}
    quantity: bridge_span_m
    value: 18.8
    unit: m
    resolution: 0.1
    tags: [input_parameter]
    scoring: {rule: scalar, tolerance: {resolution_multiple: 0.5, reason: "half the printed step (0.05 m): the preset's span is an input"}}
    maps_to: [bridge.span_m]
    notes: "running distance of the 'S' cases (e.g. 7SSFR-R). No measured profile exists on this bridge (Section 4), so it appears only in the parametric study."
  - id: S3.umeda_steel_40m.f1_hz
    source: {ref: "Section 3; Section 5.3", quote: "The first and second fundamental natural frequencies of the medium span bridge are 2.34 Hz and 3.89 Hz respectively."}
    kind: MODEL
    conditions: {study: model, bridge: umeda_steel_40m}
    quantity: bridge_freq_hz.1
    value: 2.34
    unit: Hz
    resolution: 0.01
    role: calibration
    calibrates: "bridge.umeda_steel_40m geometry (girder sections, deck): docs/architecture.md, Models calibrates the first two frequencies to 0.5 %"
    scoring:
      rule: scalar
      tolerance: {rel: 0.005, reason: "the calibration target of docs/architecture.md, Models (0.5 %); the print resolution is 0.005 Hz (0.2 %)"}
    notes: "the bridge geometry is not in the paper; these frequencies are what the generator is fitted to, so they cannot validate it. Restated in Section 5.3 (Fig. 21)."
  - id: S3.umeda_steel_40m.f2_hz
    source: {ref: "Section 3; Section 5.3", quote: "The first and second fundamental natural frequencies of the medium span bridge are 2.34 Hz and 3.89 Hz respectively."}
    kind: MODEL
    conditions: {study: model, bridge: umeda_steel_40m}
    quantity: bridge_freq_hz.2
    value: 3.89
    unit: Hz
    resolution: 0.01
    role: calibration
    calibrates: "bridge.umeda_steel_40m geometry (docs/architecture.md, Models, first two frequencies to 0.5 %)"
    scoring:
      rule: scalar
      tolerance: {rel: 0.005, reason: "the calibration target of docs/architecture.md, Models (0.5 %); print resolution 0.005 Hz (0.13 %)"}
    notes: "which mode shape (torsion or second bending) is not said; 3.89/2.34 = 1.66, far from the 4 of a simple beam's second bending mode, so probably the first torsional mode."
  - id: S3.pc_18m.f1_hz
    source: {ref: "Section 3; Section 5.3", quote: "Those natural frequencies of the short span bridge are 4.69 Hz and 6.65 Hz, respectively."}
    kind: MODEL
    conditions: {study: model, bridge: pc_18m}
    quantity: bridge_freq_hz.1
    value: 4.69
    unit: Hz
    resolution: 0.01
    role: calibration
    calibrates: "bridge.pc_18m geometry (docs/architecture.md, Models, first two frequencies to 0.5 %)"
    scoring:
      rule: scalar
      tolerance: {rel: 0.005, reason: "the calibration target of docs/architecture.md, Models (0.5 %); print resolution 0.005 Hz (0.1 %)"}
    notes: "restated in Section 5.3 (Fig. 21)."
  - id: S3.pc_18m.f2_hz
    source: {ref: "Section 3; Section 5.3", quote: "Those natural frequencies of the short span bridge are 4.69 Hz and 6.65 Hz, respectively."}
    kind: MODEL
    conditions: {study: model, bridge: pc_18m}
    quantity: bridge_freq_hz.2
    value: 6.65
    unit: Hz
    resolution: 0.01
    role: calibration
    calibrates: "bridge.pc_18m geometry (docs/architecture.md, Models, first two frequencies to 0.5 %)"
    scoring:
      rule: scalar
      tolerance: {rel: 0.005, reason: "the calibration target of docs/architecture.md, Models (0.5 %); print resolution 0.005 Hz (0.08 %)"}
    notes: "6.65/4.69 = 1.42: not a second bending mode of a simple span either."
  # ------------------------------------------------------------------ roads
  - id: S3.scr.roughness_class
    source: {ref: "Section 3; Section 5.2", quote: "the conditions of the roadway profiles are categorized as 'very smooth' or 'smooth' by comparison of power spectral density (PSD) curves shown in Figs. 7 and 8 ... very smooth roadway (SCR profile)"}
    kind: CLAIM
    conditions: {study: model, road: scr}
    quantity: road_gd_n0_m3
    range: [null, 3.2e-5]
    unit: m^3
    tags: [reading]
    scoring:
      rule: range
      scale: log
      decay_width: 1.0
      reason: >-
        SCR is 'very smooth' (Section 5.2 says so outright). The paper classifies by the 1971 ISO
        draft, whose class bounds it does not print; the project reads 'very smooth' as ISO 8608
        class A (Gd(n0) < 32e-6 m^3 at n0 = 0.1 cycle/m). Scored on log10(Gd): a class spans
        0.6 decades, so the score falls to 0 one decade outside the class.
    notes: >-
      quantity: the Gd(n0) [m^3, n0 = 0.1 cycle/m, w = 2] of the calibrated `scr` stand-in.
      docs/architecture.md, Models estimates that a class-A road gives wheel-load RMS one to two orders above
      Table 3's means, so a stand-in calibrated to Table 3 lies far below class A: inside this
      one-sided range, but a hint that the measured profile's spectrum is not an ISO w = 2 line.
  - id: S3.uer.roughness_class
    source: {ref: Section 3, quote: "the conditions of the roadway profiles are categorized as 'very smooth' or 'smooth' ... UER profile has relatively worse surface condition than that of SCR profile"}
    kind: CLAIM
    conditions: {study: model, road: uer}
    quantity: road_gd_n0_m3
    range: [3.2e-5, 1.28e-4]
    unit: m^3
    tags: [reading]
    scoring:
      rule: range
      scale: log
      decay_width: 1.0
      reason: >-
        UER is the 'smooth' one by elimination (SCR is 'very smooth'); read as ISO 8608 class B
        (32e-6 to 128e-6 m^3). Log scale, 0 one decade outside the class, as for SCR.
    notes: >-
      A reading of an unprinted classification: the 1971 ISO draft's class bounds may differ from
      ISO 8608's. If the Table-3-calibrated stand-in falls orders of magnitude below class B
      (as the estimate in docs/architecture.md, Models, suggests), this item scores 0 and says so; it must not be
      fixed by changing the calibration.
  - id: S3.uer_rougher_than_scr
    source: {ref: "Section 3; Section 5.3", quote: "UER profile has relatively worse surface condition than that of SCR profile"}
    kind: CLAIM
    conditions: {study: model, road: [scr, uer]}
    quantity: road_gd_n0_m3
    expected: "Gd(n0) of uer > Gd(n0) of scr"
    operands:
      a: {quantity: road_gd_n0_m3, conditions: {road: uer}}
      b: {quantity: road_gd_n0_m3, conditions: {road: scr}}
    unit: m^3
    scoring:
      rule: comparison
      op: ">"
      margin: 0.5
      reason: >-
        'relatively worse' read as clearly rougher: full score when a >= 2 b (relative margin
        (a - b)/max(a, b) >= 0.5; an ISO class spans a factor 4), 0.5 when equal, 0 when a <= b/2
    notes: "with roughness levels calibrated on Table 3 this checks the calibration's outcome, not an independent measurement."
