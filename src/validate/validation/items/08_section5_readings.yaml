# READINGS of what the paper leaves ambiguous (docs/architecture.md, Validation: "a source
# ambiguity is a named reading"). Each item here is the alternative reading of an item of the
# other files (the item whose id is this one's without the `.reading_<name>` suffix, which
# carries the reading the catalogue adopts); the parametric case scores both side by side
# (scorecard, readings.md, docs/findings.md). The alternatives have weight 0: scored and shown,
# never part of the total, which stays on the adopted reading.
#
# - reading_B (Table 3's "mean of DIF" row, see 05_section5_2_rms_dif.yaml's header): the
#   printed order rotated by one column, 7 DOF 1.136, 8 DOF 1.124, short 1.150, medium 1.108.
#   SCR and UER are the same under both readings. Adopted: reading A.
# - reading_tonne-force (the unit of Table 3's and Section 5.1's RMS values): kN as printed,
#   or a tonne-force (9.80665 kN). The road stand-ins are calibrated to Table 3's RMS values,
#   and the vehicle model is linear in the road's amplitude, so the tonne-force reading's
#   roads are the kN levels times 9.80665^2 = 96.17 (same seeds): every RMS then scales by
#   9.80665 exactly and scores as under kN. What the reading changes are the roads' ISO class
#   and the bridges' DIF, which the case simulates under it (runs labelled
#   reading: tonne-force, conf/case/parametric.yaml). Adopted: kN (what the paper prints).
# - reading_text-mass (the 8-DOF body mass): Table 2's 18 500 kg weighs 200.6 kN; the text's
#   190.8 kN is reproduced by 17 500 kg (conf/vehicle/dump_8dof_text_mass.yaml). The case
#   runs the 8-DOF truck's bridge cells under that mass too (runs labelled
#   reading: text-mass). Adopted: Table 2 as printed.
defaults:
  kind: ANAL
  role: validation
  weight: 0
  tags: [reading]
items:
  # ---------------------------------------------------------------- Table 3 DIF row, reading B
  - id: T3.7dof.dif_mean.reading_B
    source: {ref: Table 3, quote: 'mean of DIF, 7 DOF: 1.136 (reading B of the garbled row, see 05_section5_2_rms_dif.yaml)'}
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean
    value: 1.136
    unit: "1"
    resolution: 0.001
    tags: [reading, derived_reading]
    scoring: &dif_scoring
      rule: scalar
      tolerance: {abs: 0.03, reason: "as T3.*.dif_mean: about 25 % of the mean dynamic increment"}
  - id: T3.8dof.dif_mean.reading_B
    source: {ref: Table 3, quote: 'mean of DIF, 8 DOF: 1.124 (reading B)'}
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean
    value: 1.124
    unit: "1"
    resolution: 0.001
    tags: [reading, derived_reading]
    scoring: *dif_scoring
  - id: T3.short.dif_mean.reading_B
    source: {ref: Table 3, quote: 'mean of DIF, Short span: 1.150 (reading B)'}
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: pc_18m, speeds_kmh: sweep}
    quantity: dif.mean
    value: 1.150
    unit: "1"
    resolution: 0.001
    tags: [reading, derived_reading]
    scoring: *dif_scoring
  - id: T3.medium.dif_mean.reading_B
    source: {ref: Table 3, quote: 'mean of DIF, Medium span: 1.108 (reading B)'}
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: umeda_steel_40m, speeds_kmh: sweep}
    quantity: dif.mean
    value: 1.108
    unit: "1"
    resolution: 0.001
    tags: [reading, derived_reading]
    scoring: *dif_scoring
  # ------------------------------------------------------ the RMS unit, reading tonne-force
  - id: S3.scr.roughness_class.reading_tonne-force
    source: {ref: "Section 3; Section 5.2", quote: "very smooth roadway (SCR profile)"}
    kind: CLAIM
    conditions: {study: parametric, road: scr, reading: tonne-force}
    quantity: road_gd_n0_m3
    range: [null, 3.2e-5]
    unit: m^3
    scoring: &class_a
      rule: range
      scale: log
      decay_width: 1.0
      reason: "as S3.scr.roughness_class: 'very smooth' read as ISO 8608 class A, log scale"
    notes: "the Gd(n0) of the SCR stand-in calibrated to Table 3's RMS read in tonne-force (96.17 x the kN level)."
  - id: S3.uer.roughness_class.reading_tonne-force
    source: {ref: Section 3, quote: "UER profile has relatively worse surface condition than that of SCR profile"}
    kind: CLAIM
    conditions: {study: parametric, road: uer, reading: tonne-force}
    quantity: road_gd_n0_m3
    range: [3.2e-5, 1.28e-4]
    unit: m^3
    scoring:
      rule: range
      scale: log
      decay_width: 1.0
      reason: "as S3.uer.roughness_class: 'smooth' read as ISO 8608 class B, log scale"
    notes: "the Gd(n0) of the UER stand-in calibrated to Table 3's RMS read in tonne-force (96.17 x the kN level)."
  - id: T3.scr.dif_mean.reading_tonne-force
    source: {ref: Table 3, quote: 'mean of DIF, SCR: 1.060 (column by reading A)'}
    conditions: {study: parametric, road: scr, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, reading: tonne-force}
    quantity: dif.mean
    value: 1.060
    unit: "1"
    resolution: 0.001
    scoring: *dif_scoring
    notes: &tf_dif_notes "mean DIF over the column's bridge runs on roads calibrated to the RMS values read in tonne-force (one seed: the DIF's seed spread is below 0.005 under kN)."
  - id: T3.uer.dif_mean.reading_tonne-force
    source: {ref: Table 3, quote: 'mean of DIF, UER: 1.202 (column by reading A)'}
    conditions: {study: parametric, road: uer, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, reading: tonne-force}
    quantity: dif.mean
    value: 1.202
    unit: "1"
    resolution: 0.001
    scoring: *dif_scoring
    notes: *tf_dif_notes
  - id: T3.7dof.dif_mean.reading_tonne-force
    source: {ref: Table 3, quote: 'mean of DIF, 7 DOF: 1.150 (column by reading A)'}
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, reading: tonne-force}
    quantity: dif.mean
    value: 1.150
    unit: "1"
    resolution: 0.001
    scoring: *dif_scoring
    notes: *tf_dif_notes
  - id: T3.8dof.dif_mean.reading_tonne-force
    source: {ref: Table 3, quote: 'mean of DIF, 8 DOF: 1.108 (column by reading A)'}
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, reading: tonne-force}
    quantity: dif.mean
    value: 1.108
    unit: "1"
    resolution: 0.001
    scoring: *dif_scoring
    notes: *tf_dif_notes
  - id: T3.short.dif_mean.reading_tonne-force
    source: {ref: Table 3, quote: 'mean of DIF, Short span: 1.136 (column by reading A)'}
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: pc_18m, speeds_kmh: sweep, reading: tonne-force}
    quantity: dif.mean
    value: 1.136
    unit: "1"
    resolution: 0.001
    scoring: *dif_scoring
    notes: *tf_dif_notes
  - id: T3.medium.dif_mean.reading_tonne-force
    source: {ref: Table 3, quote: 'mean of DIF, Medium span: 1.124 (column by reading A)'}
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: umeda_steel_40m, speeds_kmh: sweep, reading: tonne-force}
    quantity: dif.mean
    value: 1.124
    unit: "1"
    resolution: 0.001
    scoring: *dif_scoring
    notes: *tf_dif_notes
  # ---------------------------------------------------- the 8-DOF body mass, reading text-mass
  - id: S3.8dof.gross_weight_kN.reading_text-mass
    source: {ref: Section 3, quote: "8 DOF model with gross weight of 190.8 kN"}
    kind: MODEL
    conditions: {study: parametric, vehicle: dump_8dof, reading: text-mass}
    quantity: static_kN.total
    value: 190.8
    unit: kN
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance: {rel: 0.002, reason: "as S3.8dof.gross_weight_kN"}
  - id: T3.8dof.front.corr_rms_dif.reading_text-mass
    source: {ref: Table 3, quote: 'Front axle, 8 DOF: co-relation coefficient (mean of RMS (kN)) 0.891 (0.542)'}
    conditions: &text_8dof {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, reading: text-mass}
    quantity: corr_rms_dif.front_axle
    value: 0.891
    unit: "1"
    resolution: 0.001
    scoring: &corr_scoring
      rule: scalar
      tolerance: {abs: 0.15, reason: "as T3.*.corr_rms_dif: the sampling standard error of a Pearson r over a column's runs"}
  - id: T3.8dof.rear.corr_rms_dif.reading_text-mass
    source: {ref: Table 3, quote: 'Rear axle, 8 DOF: co-relation coefficient (mean of RMS (kN)) 0.823 (0.696)'}
    conditions: *text_8dof
    quantity: corr_rms_dif.rear_axle
    value: 0.823
    unit: "1"
    resolution: 0.001
    scoring: *corr_scoring
  - id: T3.8dof.front.rms_mean_kN.reading_text-mass
    source: {ref: Table 3, quote: 'Front axle, 8 DOF: co-relation coefficient (mean of RMS (kN)) 0.891 (0.542)'}
    conditions: *text_8dof
    quantity: rms_kN.front_axle_mean
    value: 0.542
    unit: kN
    resolution: 0.001
    scoring: &rms_scoring
      rule: scalar
      tolerance: {rel: 0.2, reason: "as T3.*.rms_mean_kN: model-form allowance for stand-in roads matched in level only"}
  - id: T3.8dof.rear.rms_mean_kN.reading_text-mass
    source: {ref: Table 3, quote: 'Rear axle, 8 DOF: co-relation coefficient (mean of RMS (kN)) 0.823 (0.696)'}
    conditions: *text_8dof
    quantity: rms_kN.rear_axle_mean
    value: 0.696
    unit: kN
    resolution: 0.001
    scoring: *rms_scoring
  - id: T3.8dof.dif_mean.reading_text-mass
    source: {ref: Table 3, quote: 'mean of DIF, 8 DOF: 1.108 (column by reading A)'}
    conditions: *text_8dof
    quantity: dif.mean
    value: 1.108
    unit: "1"
    resolution: 0.001
    scoring: *dif_scoring
  - id: T4.8dof.bounce_hz.reading_text-mass
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 8 DOF, bounce: 3.4 Hz"}
    kind: MODEL
    conditions: *text_8dof
    quantity: domfreq_hz.median.bounce
    value: 3.4
    unit: Hz
    resolution: 0.1
    scoring: &t4_scoring
      rule: scalar
      tolerance: {rel: 0.03, reason: "as the Table 4 items"}
    notes: &t4_notes "the response-PSD peak of the motion (median over the reading's bridge runs), as the parametric case reads Table 4."
  - id: T4.8dof.pitch_hz.reading_text-mass
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 8 DOF, pitching: 3.6 Hz"}
    kind: MODEL
    conditions: *text_8dof
    quantity: domfreq_hz.median.pitch
    value: 3.6
    unit: Hz
    resolution: 0.1
    scoring: *t4_scoring
    notes: *t4_notes
  - id: T4.8dof.roll_hz.reading_text-mass
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 8 DOF, rolling: 3.5 Hz"}
    kind: MODEL
    conditions: *text_8dof
    quantity: domfreq_hz.median.roll
    value: 3.5
    unit: Hz
    resolution: 0.1
    scoring: *t4_scoring
    notes: *t4_notes
