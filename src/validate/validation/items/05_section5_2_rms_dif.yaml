# Section 5.2 "Vehicle speed effects to RMS values of dynamic wheel loads and DIF of bridges":
# Table 3, the stated trends, and Figs. 15-18 (RMS and DIF against speed; lost).
#
# READING TABLE 3 (docs/architecture.md, Validation). The text extraction kept the table's two data rows but
# scattered its third row, "mean of DIF", as loose numbers around the table: 1.108 before it,
# 1.060 after it, and 1.202 1.136 1.124 1.150 in the following paragraphs. Columns: SCR, UER
# (roadway profile), 7 DOF, 8 DOF (vehicle system), short span, medium span (bridge type). The
# correlation coefficients and mean RMS (in brackets) survive intact:
#   front axle  0.418 (0.135)  0.651 (0.775)  0.832 (0.370)  0.891 (0.542)  0.940 (0.483)  0.627 (0.428)
#   rear axle   0.587 (0.180)  0.692 (1.330)  0.870 (0.831)  0.823 (0.696)  0.835 (0.804)  0.861 (0.711)
# The six mean DIFs are assigned by the text's own statements - DIF on UER above SCR ("affected
# by roadway surface condition most severely"), 7 DOF above 8 DOF ("more seriously by the vehicle
# with long axle spacing"), short above medium ("the mean DIF of short span bridge is greater") -
# and by each pair of columns covering the same runs: SCR/UER, 7/8 DOF and short/medium each
# average 1.130 (1.131, 1.129, 1.130). Result: SCR 1.060, UER 1.202, 7 DOF 1.150, 8 DOF 1.108,
# short 1.136, medium 1.124. The largest and smallest values (1.202, 1.060) can only be the
# road pair (no other pair's mean stays 1.130 with them); the remaining four are NOT fixed by
# that: reading B (the printed order rotated by one column: 7 DOF 1.136, 8 DOF 1.124, short
# 1.150, medium 1.108) satisfies every stated inequality and pair mean too. The items carry
# reading A; the parametric case scores both side by side (table3.md). Items from this reading
# are tagged `derived_reading`.
# The same pair check on the mean RMS: SCR/UER 0.605, 7/8 DOF 0.610, short/medium 0.607 kN
# (mean of front and rear), i.e. the printed RMS are consistent to ~1 %.
#
# Quantities of the Table 3 items (one value per column = one subset of the parametric runs on a
# bridge; Table 3 needs DIF, so only bridge runs enter):
#   corr_rms_dif.front_axle / .rear_axle: Pearson r over the column's runs between the RMS of the
#     axle's dynamic wheel loads and the DIF. The paper does not print the pairing; the project's
#     reading: one point per run, RMS = mean over the axle's wheels, DIF = mean over the girders.
#   rms_kN.front_axle_mean / .rear_axle_mean: mean over the column's runs and the axle's wheels
#     (8 DOF rear axle: the four tandem wheels RFL RFR RRL RRR).
#   dif.mean: mean over the column's runs and the girders.
#
# CALIBRATION. The roughness levels of the synthetic `scr` and `uer` stand-ins are fitted to
# T3.scr.rear.rms_mean_kN and T3.uer.rear.rms_mean_kN (role: calibration) and to nothing else.
part: Section 5.2 - speed effects on RMS and DIF, Table 3
defaults:
  role: validation
items:
  # ---- column 'SCR'
  - id: T3.scr.front.corr_rms_dif
    source: {ref: Table 3, quote: 'Front axle, SCR: co-relation coefficient (mean of RMS (kN)) 0.418 (0.135)'}
    kind: ANAL
    conditions: {study: parametric, road: scr, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: corr_rms_dif.front_axle
    value: 0.418
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
    notes: "the paper reads SCR as the column without correlation ('those tendency cannot be seen ... SCR profile'); see S5.2.claim.rms_dif_corr_weaker_on_scr."
  - id: T3.scr.front.rms_mean_kN
    source: {ref: Table 3, quote: 'Front axle, SCR: co-relation coefficient (mean of RMS (kN)) 0.418 (0.135)'}
    kind: ANAL
    conditions: {study: parametric, road: scr, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.front_axle_mean
    value: 0.135
    unit: kN
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance:
        rel: 0.2
        reason: >-
          printed to 0.001 kN and internally consistent to ~1 % (the three column pairs
          average 0.605, 0.610 and 0.607 kN); the 20 % is not the paper's resolution but the
          model-form allowance for stand-in roads matched in level only (one Gd(n0) per road,
          w = 2 shape, coherence model), stated so that it can be tightened once measured
          profiles are available; the seed rule adds the sampling spread
  - id: T3.scr.rear.corr_rms_dif
    source: {ref: Table 3, quote: 'Rear axle, SCR: co-relation coefficient (mean of RMS (kN)) 0.587 (0.180)'}
    kind: ANAL
    conditions: {study: parametric, road: scr, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: corr_rms_dif.rear_axle
    value: 0.587
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
  - id: T3.scr.rear.rms_mean_kN
    source: {ref: Table 3, quote: 'Rear axle, SCR: co-relation coefficient (mean of RMS (kN)) 0.587 (0.180)'}
    kind: ANAL
    conditions: {study: parametric, road: scr, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.rear_axle_mean
    value: 0.180
    unit: kN
    resolution: 0.001
    role: calibration
    calibrates: "road.scr roughness level (the Gd(n0) of the synthetic SCR stand-in)"
    scoring:
      rule: scalar
      tolerance: {rel: 0.05, reason: "calibration target: the calibrated level must reproduce this mean to 5 % (seed-averaged); the print resolution is 0.001 kN"}
    notes: >-
      CALIBRATION ITEM: the one number per road the stand-in's roughness level is fitted to.
      The rear axle is used (its wheels dominate the RMS and the DIF); the SCR front-axle
      mean and every other RMS item stay for validation. The other columns of Table 3 pool the
      same runs differently (by vehicle, by span), so they are not independent of this
      calibration: they test how the model splits the calibrated level between vehicles and spans.
  - id: T3.scr.dif_mean
    source: {ref: Table 3, quote: 'mean of DIF, SCR: 1.060 (column assigned by reading, see file header)'}
    kind: ANAL
    conditions: {study: parametric, road: scr, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean
    value: 1.060
    unit: "1"
    resolution: 0.001
    tags: [derived_reading]
    scoring:
      rule: scalar
      tolerance: {abs: 0.03, reason: "DIF is scored on its increment: 0.03 is about 25 % of the mean dynamic increment (0.13); a relative error on DIF itself would hide a 100 % error in the increment"}
    notes: "mean over the column's runs and the girders. The value's column was recovered from the garbled extraction (file header); docs/architecture.md, Validation records the same reading."
  # ---- column 'UER'
  - id: T3.uer.front.corr_rms_dif
    source: {ref: Table 3, quote: 'Front axle, UER: co-relation coefficient (mean of RMS (kN)) 0.651 (0.775)'}
    kind: ANAL
    conditions: {study: parametric, road: uer, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: corr_rms_dif.front_axle
    value: 0.651
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
    notes: "the paper reads SCR as the column without correlation ('those tendency cannot be seen ... SCR profile'); see S5.2.claim.rms_dif_corr_weaker_on_scr."
  - id: T3.uer.front.rms_mean_kN
    source: {ref: Table 3, quote: 'Front axle, UER: co-relation coefficient (mean of RMS (kN)) 0.651 (0.775)'}
    kind: ANAL
    conditions: {study: parametric, road: uer, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.front_axle_mean
    value: 0.775
    unit: kN
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance:
        rel: 0.2
        reason: >-
          printed to 0.001 kN and internally consistent to ~1 % (the three column pairs
          average 0.605, 0.610 and 0.607 kN); the 20 % is not the paper's resolution but the
          model-form allowance for stand-in roads matched in level only (one Gd(n0) per road,
          w = 2 shape, coherence model), stated so that it can be tightened once measured
          profiles are available; the seed rule adds the sampling spread
  - id: T3.uer.rear.corr_rms_dif
    source: {ref: Table 3, quote: 'Rear axle, UER: co-relation coefficient (mean of RMS (kN)) 0.692 (1.330)'}
    kind: ANAL
    conditions: {study: parametric, road: uer, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: corr_rms_dif.rear_axle
    value: 0.692
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
  - id: T3.uer.rear.rms_mean_kN
    source: {ref: Table 3, quote: 'Rear axle, UER: co-relation coefficient (mean of RMS (kN)) 0.692 (1.330)'}
    kind: ANAL
    conditions: {study: parametric, road: uer, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.rear_axle_mean
    value: 1.330
    unit: kN
    resolution: 0.001
    role: calibration
    calibrates: "road.uer roughness level (the Gd(n0) of the synthetic UER stand-in)"
    scoring:
      rule: scalar
      tolerance: {rel: 0.05, reason: "calibration target: the calibrated level must reproduce this mean to 5 % (seed-averaged); the print resolution is 0.001 kN"}
    notes: >-
      CALIBRATION ITEM: the one number per road the stand-in's roughness level is fitted to.
      The rear axle is used (its wheels dominate the RMS and the DIF); the UER front-axle
      mean and every other RMS item stay for validation. The other columns of Table 3 pool the
      same runs differently (by vehicle, by span), so they are not independent of this
      calibration: they test how the model splits the calibrated level between vehicles and spans.
  - id: T3.uer.dif_mean
    source: {ref: Table 3, quote: 'mean of DIF, UER: 1.202 (column assigned by reading, see file header)'}
    kind: ANAL
    conditions: {study: parametric, road: uer, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean
    value: 1.202
    unit: "1"
    resolution: 0.001
    tags: [derived_reading]
    scoring:
      rule: scalar
      tolerance: {abs: 0.03, reason: "DIF is scored on its increment: 0.03 is about 25 % of the mean dynamic increment (0.13); a relative error on DIF itself would hide a 100 % error in the increment"}
    notes: "mean over the column's runs and the girders. The value's column was recovered from the garbled extraction (file header); docs/architecture.md, Validation records the same reading."
  # ---- column '7 DOF'
  - id: T3.7dof.front.corr_rms_dif
    source: {ref: Table 3, quote: 'Front axle, 7 DOF: co-relation coefficient (mean of RMS (kN)) 0.832 (0.370)'}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: corr_rms_dif.front_axle
    value: 0.832
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
  - id: T3.7dof.front.rms_mean_kN
    source: {ref: Table 3, quote: 'Front axle, 7 DOF: co-relation coefficient (mean of RMS (kN)) 0.832 (0.370)'}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.front_axle_mean
    value: 0.370
    unit: kN
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance:
        rel: 0.2
        reason: >-
          printed to 0.001 kN and internally consistent to ~1 % (the three column pairs
          average 0.605, 0.610 and 0.607 kN); the 20 % is not the paper's resolution but the
          model-form allowance for stand-in roads matched in level only (one Gd(n0) per road,
          w = 2 shape, coherence model), stated so that it can be tightened once measured
          profiles are available; the seed rule adds the sampling spread
  - id: T3.7dof.rear.corr_rms_dif
    source: {ref: Table 3, quote: 'Rear axle, 7 DOF: co-relation coefficient (mean of RMS (kN)) 0.870 (0.831)'}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: corr_rms_dif.rear_axle
    value: 0.870
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
  - id: T3.7dof.rear.rms_mean_kN
    source: {ref: Table 3, quote: 'Rear axle, 7 DOF: co-relation coefficient (mean of RMS (kN)) 0.870 (0.831)'}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.rear_axle_mean
    value: 0.831
    unit: kN
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance:
        rel: 0.2
        reason: >-
          printed to 0.001 kN and internally consistent to ~1 % (the three column pairs
          average 0.605, 0.610 and 0.607 kN); the 20 % is not the paper's resolution but the
          model-form allowance for stand-in roads matched in level only (one Gd(n0) per road,
          w = 2 shape, coherence model), stated so that it can be tightened once measured
          profiles are available; the seed rule adds the sampling spread
  - id: T3.7dof.dif_mean
    source: {ref: Table 3, quote: 'mean of DIF, 7 DOF: 1.150 (column assigned by reading, see file header)'}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean
    value: 1.150
    unit: "1"
    resolution: 0.001
    tags: [derived_reading]
    scoring:
      rule: scalar
      tolerance: {abs: 0.03, reason: "DIF is scored on its increment: 0.03 is about 25 % of the mean dynamic increment (0.13); a relative error on DIF itself would hide a 100 % error in the increment"}
    notes: "mean over the column's runs and the girders. The value's column was recovered from the garbled extraction (file header); docs/architecture.md, Validation records the same reading."
  # ---- column '8 DOF'
  - id: T3.8dof.front.corr_rms_dif
    source: {ref: Table 3, quote: 'Front axle, 8 DOF: co-relation coefficient (mean of RMS (kN)) 0.891 (0.542)'}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: corr_rms_dif.front_axle
    value: 0.891
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
  - id: T3.8dof.front.rms_mean_kN
    source: {ref: Table 3, quote: 'Front axle, 8 DOF: co-relation coefficient (mean of RMS (kN)) 0.891 (0.542)'}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.front_axle_mean
    value: 0.542
    unit: kN
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance:
        rel: 0.2
        reason: >-
          printed to 0.001 kN and internally consistent to ~1 % (the three column pairs
          average 0.605, 0.610 and 0.607 kN); the 20 % is not the paper's resolution but the
          model-form allowance for stand-in roads matched in level only (one Gd(n0) per road,
          w = 2 shape, coherence model), stated so that it can be tightened once measured
          profiles are available; the seed rule adds the sampling spread
  - id: T3.8dof.rear.corr_rms_dif
    source: {ref: Table 3, quote: 'Rear axle, 8 DOF: co-relation coefficient (mean of RMS (kN)) 0.823 (0.696)'}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: corr_rms_dif.rear_axle
    value: 0.823
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
  - id: T3.8dof.rear.rms_mean_kN
    source: {ref: Table 3, quote: 'Rear axle, 8 DOF: co-relation coefficient (mean of RMS (kN)) 0.823 (0.696)'}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.rear_axle_mean
    value: 0.696
    unit: kN
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance:
        rel: 0.2
        reason: >-
          printed to 0.001 kN and internally consistent to ~1 % (the three column pairs
          average 0.605, 0.610 and 0.607 kN); the 20 % is not the paper's resolution but the
          model-form allowance for stand-in roads matched in level only (one Gd(n0) per road,
          w = 2 shape, coherence model), stated so that it can be tightened once measured
          profiles are available; the seed rule adds the sampling spread
  - id: T3.8dof.dif_mean
    source: {ref: Table 3, quote: 'mean of DIF, 8 DOF: 1.108 (column assigned by reading, see file header)'}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean
    value: 1.108
    unit: "1"
    resolution: 0.001
    tags: [derived_reading]
    scoring:
      rule: scalar
      tolerance: {abs: 0.03, reason: "DIF is scored on its increment: 0.03 is about 25 % of the mean dynamic increment (0.13); a relative error on DIF itself would hide a 100 % error in the increment"}
    notes: "mean over the column's runs and the girders. The value's column was recovered from the garbled extraction (file header); docs/architecture.md, Validation records the same reading."
  # ---- column 'Short span'
  - id: T3.short.front.corr_rms_dif
    source: {ref: Table 3, quote: 'Front axle, Short span: co-relation coefficient (mean of RMS (kN)) 0.940 (0.483)'}
    kind: ANAL
    conditions: {study: parametric, bridge: pc_18m, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: corr_rms_dif.front_axle
    value: 0.940
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
  - id: T3.short.front.rms_mean_kN
    source: {ref: Table 3, quote: 'Front axle, Short span: co-relation coefficient (mean of RMS (kN)) 0.940 (0.483)'}
    kind: ANAL
    conditions: {study: parametric, bridge: pc_18m, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: rms_kN.front_axle_mean
    value: 0.483
    unit: kN
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance:
        rel: 0.2
        reason: >-
          printed to 0.001 kN and internally consistent to ~1 % (the three column pairs
          average 0.605, 0.610 and 0.607 kN); the 20 % is not the paper's resolution but the
          model-form allowance for stand-in roads matched in level only (one Gd(n0) per road,
          w = 2 shape, coherence model), stated so that it can be tightened once measured
          profiles are available; the seed rule adds the sampling spread
  - id: T3.short.rear.corr_rms_dif
    source: {ref: Table 3, quote: 'Rear axle, Short span: co-relation coefficient (mean of RMS (kN)) 0.835 (0.804)'}
    kind: ANAL
    conditions: {study: parametric, bridge: pc_18m, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: corr_rms_dif.rear_axle
    value: 0.835
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
  - id: T3.short.rear.rms_mean_kN
    source: {ref: Table 3, quote: 'Rear axle, Short span: co-relation coefficient (mean of RMS (kN)) 0.835 (0.804)'}
    kind: ANAL
    conditions: {study: parametric, bridge: pc_18m, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: rms_kN.rear_axle_mean
    value: 0.804
    unit: kN
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance:
        rel: 0.2
        reason: >-
          printed to 0.001 kN and internally consistent to ~1 % (the three column pairs
          average 0.605, 0.610 and 0.607 kN); the 20 % is not the paper's resolution but the
          model-form allowance for stand-in roads matched in level only (one Gd(n0) per road,
          w = 2 shape, coherence model), stated so that it can be tightened once measured
          profiles are available; the seed rule adds the sampling spread
  - id: T3.short.dif_mean
    source: {ref: Table 3, quote: 'mean of DIF, Short span: 1.136 (column assigned by reading, see file header)'}
    kind: ANAL
    conditions: {study: parametric, bridge: pc_18m, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: dif.mean
    value: 1.136
    unit: "1"
    resolution: 0.001
    tags: [derived_reading]
    scoring:
      rule: scalar
      tolerance: {abs: 0.03, reason: "DIF is scored on its increment: 0.03 is about 25 % of the mean dynamic increment (0.13); a relative error on DIF itself would hide a 100 % error in the increment"}
    notes: "mean over the column's runs and the girders. The value's column was recovered from the garbled extraction (file header); docs/architecture.md, Validation records the same reading."
  # ---- column 'Medium span'
  - id: T3.medium.front.corr_rms_dif
    source: {ref: Table 3, quote: 'Front axle, Medium span: co-relation coefficient (mean of RMS (kN)) 0.627 (0.428)'}
    kind: ANAL
    conditions: {study: parametric, bridge: umeda_steel_40m, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: corr_rms_dif.front_axle
    value: 0.627
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
  - id: T3.medium.front.rms_mean_kN
    source: {ref: Table 3, quote: 'Front axle, Medium span: co-relation coefficient (mean of RMS (kN)) 0.627 (0.428)'}
    kind: ANAL
    conditions: {study: parametric, bridge: umeda_steel_40m, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: rms_kN.front_axle_mean
    value: 0.428
    unit: kN
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance:
        rel: 0.2
        reason: >-
          printed to 0.001 kN and internally consistent to ~1 % (the three column pairs
          average 0.605, 0.610 and 0.607 kN); the 20 % is not the paper's resolution but the
          model-form allowance for stand-in roads matched in level only (one Gd(n0) per road,
          w = 2 shape, coherence model), stated so that it can be tightened once measured
          profiles are available; the seed rule adds the sampling spread
  - id: T3.medium.rear.corr_rms_dif
    source: {ref: Table 3, quote: 'Rear axle, Medium span: co-relation coefficient (mean of RMS (kN)) 0.861 (0.711)'}
    kind: ANAL
    conditions: {study: parametric, bridge: umeda_steel_40m, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: corr_rms_dif.rear_axle
    value: 0.861
    unit: "1"
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "the sampling standard error of a Pearson r over a column's runs, (1 - r^2)/sqrt(n - 1), is 0.03-0.2 for n = 10-40; the printed 3 decimals are far finer"}
  - id: T3.medium.rear.rms_mean_kN
    source: {ref: Table 3, quote: 'Rear axle, Medium span: co-relation coefficient (mean of RMS (kN)) 0.861 (0.711)'}
    kind: ANAL
    conditions: {study: parametric, bridge: umeda_steel_40m, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: rms_kN.rear_axle_mean
    value: 0.711
    unit: kN
    resolution: 0.001
    scoring:
      rule: scalar
      tolerance:
        rel: 0.2
        reason: >-
          printed to 0.001 kN and internally consistent to ~1 % (the three column pairs
          average 0.605, 0.610 and 0.607 kN); the 20 % is not the paper's resolution but the
          model-form allowance for stand-in roads matched in level only (one Gd(n0) per road,
          w = 2 shape, coherence model), stated so that it can be tightened once measured
          profiles are available; the seed rule adds the sampling spread
  - id: T3.medium.dif_mean
    source: {ref: Table 3, quote: 'mean of DIF, Medium span: 1.124 (column assigned by reading, see file header)'}
    kind: ANAL
    conditions: {study: parametric, bridge: umeda_steel_40m, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: dif.mean
    value: 1.124
    unit: "1"
    resolution: 0.001
    tags: [derived_reading]
    scoring:
      rule: scalar
      tolerance: {abs: 0.03, reason: "DIF is scored on its increment: 0.03 is about 25 % of the mean dynamic increment (0.13); a relative error on DIF itself would hide a 100 % error in the increment"}
    notes: "mean over the column's runs and the girders. The value's column was recovered from the garbled extraction (file header); docs/architecture.md, Validation records the same reading."
  # ------------------------------------------------------------------ stated trends
  - id: S5.2.claim.rms_increases_with_speed.7dof_scr
    source: {ref: "Section 5.2; Fig. 15; Conclusion (2)", quote: "The RMS values of dynamic wheel loads fluctuate with variable vehicle speeds, however they have a tendency to increase with speed as shown in Figs. 15a and b to Figs. 18a and b."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.mean_all_wheels
    x_quantity: speed_kmh
    expected: increasing
    unit: kN
    scoring:
      rule: trend
      statistic: spearman
      full_strength: 0.5
      reason: "'fluctuate ... however they have a tendency to increase': a monotone tendency, not a monotone curve; Spearman rho >= 0.5 over the sweep scores 1, falling linearly to 0 at rho = 0"
    notes: "one point per speed: the mean RMS over the wheels (and both bridges) at that speed."
  - id: S5.2.claim.rms_increases_with_speed.7dof_uer
    source: {ref: "Section 5.2; Fig. 16; Conclusion (2)", quote: "they have a tendency to increase with speed as shown in Figs. 15a and b to Figs. 18a and b"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.mean_all_wheels
    x_quantity: speed_kmh
    expected: increasing
    unit: kN
    scoring: {rule: trend, statistic: spearman, full_strength: 0.5, reason: "as S5.2.claim.rms_increases_with_speed.7dof_scr"}
    notes: "as the 7-DOF SCR claim."
  - id: S5.2.claim.rms_increases_with_speed.8dof_scr
    source: {ref: "Section 5.2; Fig. 17; Conclusion (2)", quote: "they have a tendency to increase with speed as shown in Figs. 15a and b to Figs. 18a and b"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: dump_8dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.mean_all_wheels
    x_quantity: speed_kmh
    expected: increasing
    unit: kN
    scoring: {rule: trend, statistic: spearman, full_strength: 0.5, reason: "as S5.2.claim.rms_increases_with_speed.7dof_scr"}
    notes: "Fig. 17's caption is lost; by the pattern of Figs. 15, 16 and 18 it is the 8-DOF truck on SCR."
  - id: S5.2.claim.rms_increases_with_speed.8dof_uer
    source: {ref: "Section 5.2; Fig. 18; Conclusion (2)", quote: "they have a tendency to increase with speed as shown in Figs. 15a and b to Figs. 18a and b"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: dump_8dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.mean_all_wheels
    x_quantity: speed_kmh
    expected: increasing
    unit: kN
    scoring: {rule: trend, statistic: spearman, full_strength: 0.5, reason: "as S5.2.claim.rms_increases_with_speed.7dof_scr"}
    notes: "as the 7-DOF SCR claim."
  - id: S5.2.claim.rms_left_right_differ
    source: {ref: "Section 5.2; Conclusion (2)", quote: "But RMS values at the left and right wheels have a little different tendency due to rolling and parallel hop motions."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.left_right_mean_abs_rel_diff
    range: [0.02, 0.5]
    unit: "1"
    tags: [reading]
    scoring:
      rule: range
      decay_width: 0.05
      reason: >-
        'a little different': the mean over runs and axles of |RMS_left - RMS_right| /
        mean(RMS_left, RMS_right) lies between 2 % (different) and 50 % (still 'a little');
        the bounds are a reading, not printed; the score falls to 0 five points outside
    notes: "the cause the paper gives (different left/right profiles, rolling, hop) is exactly what the left/right coherence model of the stand-in roads controls: identical tracks would give 0."
  - id: S5.2.claim.dif_internal_external_differ
    source: {ref: Section 5.2, quote: "Also it shows that there exists some differences between DIF of the internal and external girders as shown in Fig. 15c to Fig. 18c, which may be affected by external loads occurred at the left and right wheel of the running vehicle."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.internal_external_mean_abs_diff
    range: [0.01, null]
    unit: "1"
    tags: [reading]
    scoring:
      rule: range
      decay_width: 0.01
      reason: "'some differences': a mean |DIF_external - DIF_internal| of at least 0.01, the smallest DIF difference the paper discusses (short vs medium span, 1.136 vs 1.124); 0 at no difference"
    notes: "external = the two outer girders, internal = the others (docs/architecture.md, Conventions)."
  - id: S5.2.claim.dif_tracks_rms
    source: {ref: Section 5.2, quote: "The tendency of DIF variation with respect to vehicle speeds (Figs. 15c-18c) is similar to that of RMS values of wheel load ... it is possible to read a little strong co-relation between RMS values of wheel load and DIF of bridge responses"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean
    x_quantity: rms_kN.mean_all_wheels
    expected: increasing
    unit: "1"
    scoring:
      rule: trend
      statistic: pearson
      full_strength: 0.6
      reason: "'a little strong co-relation': Pearson r between per-run DIF and RMS of 0.6 or more scores 1 (Table 3's columns range 0.42-0.94, median 0.83)"
    notes: "pooled over all bridge runs; Table 3's correlation items score the same relation per column."
  - id: S5.2.claim.rms_dif_corr_weaker_on_scr
    source: {ref: Section 5.2, quote: "However those tendency cannot be seen in the case of vehicle running on very smooth roadway (SCR profile)."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: corr_rms_dif.mean_of_axles
    expected: "RMS-DIF correlation on UER > on SCR"
    operands:
      a: {quantity: corr_rms_dif.mean_of_axles, conditions: {road: uer}}
      b: {quantity: corr_rms_dif.mean_of_axles, conditions: {road: scr}}
    unit: "1"
    scoring:
      rule: comparison
      op: ">"
      margin: 0.1
      scale: abs
      reason: "an absolute margin on correlation coefficients: full score when UER's (front + rear)/2 r exceeds SCR's by 0.1 (Table 3: 0.672 vs 0.503); 0.5 when equal"
    notes: "the paper's explanation: on a very smooth road the wheel loads cannot excite the bridge, whose DIF then follows its own frequency and stiffness."
  - id: S5.2.claim.dif_uer_gt_scr
    source: {ref: "Section 5.2; Conclusion (3)", quote: "It can also be seen that DIF of bridges are strongly affected by surface condition (Fig. 15c vs. Fig. 16c and Fig. 17c vs. Fig. 18c)"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean
    expected: "mean DIF on UER > on SCR"
    operands:
      a: {quantity: dif.mean, conditions: {road: uer}}
      b: {quantity: dif.mean, conditions: {road: scr}}
    unit: "1"
    scoring:
      rule: comparison
      op: ">"
      offset: 1.0
      margin: 0.25
      reason: "compared on the dynamic increments DIF - 1: 'strongly affected' = UER's increment at least 25 % (relative) above SCR's for full score (Table 3: 0.202 vs 0.060)"
    notes: "the direction is the one the text states; Table 3's mean DIF (derived reading) agrees."
  - id: S5.2.claim.dif_7dof_gt_8dof
    source: {ref: "Section 5.2; Conclusion (3)", quote: "The DIF of the bridges is also affected more seriously by the vehicle with long axle spacing (7 DOF vehicle system, lambda_x = 6.2 m) than vehicle of short axle spacing (8 DOF vehicle system, lambda_x = 3.99 m)."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean
    expected: "mean DIF of the 7-DOF truck > of the 8-DOF truck"
    operands:
      a: {quantity: dif.mean, conditions: {vehicle: tno_7dof}}
      b: {quantity: dif.mean, conditions: {vehicle: dump_8dof}}
    unit: "1"
    scoring:
      rule: comparison
      op: ">"
      offset: 1.0
      margin: 0.25
      reason: "on the increments DIF - 1; 'more seriously' = 25 % larger increment for full score (Table 3: 0.150 vs 0.108, 28 %)"
    notes: "the paper attributes part of it to the 8-DOF truck's larger weight (static deflection grows with weight)."
  - id: S5.2.claim.rear_rms_7dof_gt_8dof
    source: {ref: "Section 5.2; Conclusion (3)", quote: "Because the mean RMS value of the dynamic wheel loads at rear axle of the 7 DOF is greater than that of 8 DOF vehicle system despite of its lighter weight."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.rear_axle_mean
    expected: "rear-axle mean RMS of the 7-DOF truck > of the 8-DOF truck"
    operands:
      a: {quantity: rms_kN.rear_axle_mean, conditions: {vehicle: tno_7dof}}
      b: {quantity: rms_kN.rear_axle_mean, conditions: {vehicle: dump_8dof}}
    unit: kN
    scoring:
      rule: comparison
      op: ">"
      margin: 0.1
      reason: "full score when the 7-DOF rear-axle mean exceeds the 8-DOF one by 10 % of the larger (Table 3: 0.831 vs 0.696 kN, 16 %)"
    notes: "Table 3's own numbers agree (T3.7dof.rear.rms_mean_kN > T3.8dof.rear.rms_mean_kN)."
  - id: S5.2.claim.dif_short_gt_medium
    source: {ref: Section 5.2, quote: "In addition, the mean DIF of short span bridge is greater than that of medium span bridge as specified in most of countries."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean
    expected: "mean DIF of the short span > of the medium span"
    operands:
      a: {quantity: dif.mean, conditions: {bridge: pc_18m}}
      b: {quantity: dif.mean, conditions: {bridge: umeda_steel_40m}}
    unit: "1"
    scoring:
      rule: comparison
      op: ">"
      offset: 1.0
      margin: 0.05
      reason: "on the increments DIF - 1; the stated difference is small (Table 3: 0.136 vs 0.124, 9 %), so 5 % of the larger increment gives full score"
  - id: S5.2.claim.road_effect_largest.rms
    source: {ref: "Section 5.2; Conclusion (3)", quote: "It is possible to read that the DIF of bridge as well as RMS values of dynamic wheel loads are affected by roadway surface condition most severely as expected, from the mean values of the DIF and RMS values in Table 3."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.mean_all_wheels
    expected: "ratio of mean RMS between the roads > the largest ratio between the vehicles or between the spans"
    operands:
      a: {quantity: "ratio: rms_kN.mean_all_wheels (uer / scr)"}
      b: {quantity: "max of ratios: rms_kN.mean_all_wheels (7 DOF / 8 DOF, short / medium), each taken >= 1"}
    unit: "1"
    scoring:
      rule: comparison
      op: ">"
      margin: 0.25
      reason: "'most severely': the road ratio must clearly dominate, by 25 % of the larger ratio for full score (Table 3: 6.7 vs at most 1.13)"
  - id: S5.2.claim.road_effect_largest.dif
    source: {ref: "Section 5.2; Conclusion (3)", quote: "the DIF of bridge as well as RMS values of dynamic wheel loads are affected by roadway surface condition most severely"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean
    expected: "ratio of mean dynamic increments (DIF - 1) between the roads > the largest such ratio between the vehicles or between the spans"
    operands:
      a: {quantity: "ratio: (dif.mean - 1) (uer / scr)"}
      b: {quantity: "max of ratios: (dif.mean - 1) (7 DOF / 8 DOF, short / medium), each taken >= 1"}
    unit: "1"
    scoring:
      rule: comparison
      op: ">"
      margin: 0.25
      reason: "as the RMS claim (Table 3 derived reading: 3.4 vs at most 1.39)"
    tags: [derived_reading]
  - id: S5.2.claim.dif_speed_trend_follows_rms_trend
    source: {ref: Section 5.2, quote: "The tendency of DIF variation with respect to vehicle speeds (Figs. 15c-18c) is similar to that of RMS values of wheel load (Figs. 15a and b-Figs. 18a and b)."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: dif.mean@speed
    x_quantity: rms_kN.mean_all_wheels@speed
    expected: increasing
    unit: "1"
    tags: [reading]
    scoring:
      rule: trend
      statistic: pearson
      full_strength: 0.8
      reason: "'the tendency ... is similar': the speed curve of the mean DIF against the speed curve of the mean RMS (one point per speed, means over the bridge runs), Pearson r >= 0.8 scores 1, falling linearly to 0 at r = 0"
    notes: "unlike S5.2.claim.dif_tracks_rms (one point per run), this compares the two curves over speed, which is what the sentence says."
  - id: S5.2.claim.rms_left_right_trend_differ
    source: {ref: "Section 5.2; Conclusion (2)", quote: "But RMS values at the left and right wheels have a little different tendency due to rolling and parallel hop motions."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: rms_kN.left_right_trend_decorrelation
    range: [0.005, 0.5]
    unit: "1"
    tags: [reading]
    scoring:
      rule: range
      decay_width: 0.005
      reason: >-
        'a little different tendency', read as a difference in the speed trend, not only in
        level: 1 - Pearson r between the left and the right wheel's RMS-vs-speed curves (each
        axle, vehicle, road and span; mean), between 0.005 (different) and 0.5 (still 'a
        little'); the bounds are a reading, not printed
    notes: "S5.2.claim.rms_left_right_differ scores the difference in level; this one the difference in tendency."
  # ------------------------------------------------------------------ Figs. 15-18 (lost)
  - id: F15a.7dof.scr.rms_vs_speed
    source: {ref: "Fig. 15; Section 5.2", quote: "Fig. 15 RMS and DIF variation according to vehicle speed (7 DOF, SCR profile) ... RMS values ... as shown in Figs. 15a and b to Figs. 18a and b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [rigid, pc_18m, umeda_steel_40m], speeds_kmh: sweep, axle: front}
    quantity: rms_kN.*
    x_quantity: speed_kmh
    unit: kN
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F15a.7dof.scr.rms_vs_speed.csv, datasets: [7SSFL-R, 7SSFR-R, 7SMFL-R, 7SMFR-R, 7SSFL-B, 7SSFR-B, 7SMFL-B, 7SMFR-B]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.2, reason: "each digitised point against the simulated RMS at that speed (interpolated); the model-form allowance of the Table 3 RMS items"}
    notes: "panel (a) read as the front-axle wheels; datasets named by the paper's case labels (parse with validate.reference.parse_case_label); the expected set is a guess from the nomenclature - use the legend's labels."
  - id: F15b.7dof.scr.rms_vs_speed
    source: {ref: "Fig. 15; Section 5.2", quote: "Fig. 15 RMS and DIF variation according to vehicle speed (7 DOF, SCR profile) ... RMS values ... as shown in Figs. 15a and b to Figs. 18a and b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [rigid, pc_18m, umeda_steel_40m], speeds_kmh: sweep, axle: rear}
    quantity: rms_kN.*
    x_quantity: speed_kmh
    unit: kN
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F15b.7dof.scr.rms_vs_speed.csv, datasets: [7SSRL-R, 7SSRR-R, 7SMRL-R, 7SMRR-R, 7SSRL-B, 7SSRR-B, 7SMRL-B, 7SMRR-B]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.2, reason: "each digitised point against the simulated RMS at that speed (interpolated); the model-form allowance of the Table 3 RMS items"}
    notes: "panel (b) read as the rear-axle wheels; datasets named by the paper's case labels (parse with validate.reference.parse_case_label); the expected set is a guess from the nomenclature - use the legend's labels."
  - id: F15c.7dof.scr.dif_vs_speed
    source: {ref: "Fig. 15; Section 5.2", quote: "Fig. 15 RMS and DIF variation according to vehicle speed (7 DOF, SCR profile) ... DIF of the internal and external girders as shown in Fig. 15c to Fig. 18c"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, girder_class: [external, internal]}
    quantity: dif.*
    x_quantity: speed_kmh
    unit: "1"
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F15c.7dof.scr.dif_vs_speed.csv, datasets: [7SS-E, 7SS-I, 7SM-E, 7SM-I]}
    scoring:
      rule: pointwise
      tolerance: {abs: 0.03, reason: "each digitised point against the simulated DIF at that speed; 0.03 is ~25 % of the mean dynamic increment (see Table 3 DIF items)"}
    notes: "datasets named by the paper's girder labels (e.g. '7 SM-E' = 7dof, SCR, medium span, external girder)."
  - id: F16a.7dof.uer.rms_vs_speed
    source: {ref: "Fig. 16; Section 5.2", quote: "Fig. 16 RMS and DIF variation according to vehicle speed (7 DOF, UER profile) ... RMS values ... as shown in Figs. 15a and b to Figs. 18a and b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [rigid, pc_18m, umeda_steel_40m], speeds_kmh: sweep, axle: front}
    quantity: rms_kN.*
    x_quantity: speed_kmh
    unit: kN
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F16a.7dof.uer.rms_vs_speed.csv, datasets: [7USFL-R, 7USFR-R, 7UMFL-R, 7UMFR-R, 7USFL-B, 7USFR-B, 7UMFL-B, 7UMFR-B]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.2, reason: "each digitised point against the simulated RMS at that speed (interpolated); the model-form allowance of the Table 3 RMS items"}
    notes: "panel (a) read as the front-axle wheels; datasets named by the paper's case labels (parse with validate.reference.parse_case_label); the expected set is a guess from the nomenclature - use the legend's labels."
  - id: F16b.7dof.uer.rms_vs_speed
    source: {ref: "Fig. 16; Section 5.2", quote: "Fig. 16 RMS and DIF variation according to vehicle speed (7 DOF, UER profile) ... RMS values ... as shown in Figs. 15a and b to Figs. 18a and b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [rigid, pc_18m, umeda_steel_40m], speeds_kmh: sweep, axle: rear}
    quantity: rms_kN.*
    x_quantity: speed_kmh
    unit: kN
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F16b.7dof.uer.rms_vs_speed.csv, datasets: [7USRL-R, 7USRR-R, 7UMRL-R, 7UMRR-R, 7USRL-B, 7USRR-B, 7UMRL-B, 7UMRR-B]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.2, reason: "each digitised point against the simulated RMS at that speed (interpolated); the model-form allowance of the Table 3 RMS items"}
    notes: "panel (b) read as the rear-axle wheels; datasets named by the paper's case labels (parse with validate.reference.parse_case_label); the expected set is a guess from the nomenclature - use the legend's labels."
  - id: F16c.7dof.uer.dif_vs_speed
    source: {ref: "Fig. 16; Section 5.2", quote: "Fig. 16 RMS and DIF variation according to vehicle speed (7 DOF, UER profile) ... DIF of the internal and external girders as shown in Fig. 15c to Fig. 18c"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, girder_class: [external, internal]}
    quantity: dif.*
    x_quantity: speed_kmh
    unit: "1"
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F16c.7dof.uer.dif_vs_speed.csv, datasets: [7US-E, 7US-I, 7UM-E, 7UM-I]}
    scoring:
      rule: pointwise
      tolerance: {abs: 0.03, reason: "each digitised point against the simulated DIF at that speed; 0.03 is ~25 % of the mean dynamic increment (see Table 3 DIF items)"}
    notes: "datasets named by the paper's girder labels (e.g. '7 UM-E' = 7dof, UER, medium span, external girder)."
  - id: F17a.8dof.scr.rms_vs_speed
    source: {ref: "Fig. 17; Section 5.2", quote: "(caption of Fig. 17 lost) vehicle type or axle spacing (Fig. 15c vs. Fig. 17c and Fig. 16c vs. Fig. 18c) ... RMS values ... as shown in Figs. 15a and b to Figs. 18a and b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: scr, bridge: [rigid, pc_18m, umeda_steel_40m], speeds_kmh: sweep, axle: front}
    quantity: rms_kN.*
    x_quantity: speed_kmh
    unit: kN
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F17a.8dof.scr.rms_vs_speed.csv, datasets: [8SSFL-R, 8SSFR-R, 8SMFL-R, 8SMFR-R, 8SSFL-B, 8SSFR-B, 8SMFL-B, 8SMFR-B]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.2, reason: "each digitised point against the simulated RMS at that speed (interpolated); the model-form allowance of the Table 3 RMS items"}
    notes: "panel (a) read as the front-axle wheels; datasets named by the paper's case labels (parse with validate.reference.parse_case_label); the expected set is a guess from the nomenclature - use the legend's labels."
  - id: F17b.8dof.scr.rms_vs_speed
    source: {ref: "Fig. 17; Section 5.2", quote: "(caption of Fig. 17 lost) vehicle type or axle spacing (Fig. 15c vs. Fig. 17c and Fig. 16c vs. Fig. 18c) ... RMS values ... as shown in Figs. 15a and b to Figs. 18a and b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: scr, bridge: [rigid, pc_18m, umeda_steel_40m], speeds_kmh: sweep, axle: rear}
    quantity: rms_kN.*
    x_quantity: speed_kmh
    unit: kN
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F17b.8dof.scr.rms_vs_speed.csv, datasets: [8SSRFL-R, 8SSRFR-R, 8SSRRL-R, 8SSRRR-R, 8SMRFL-R, 8SMRFR-R, 8SMRRL-R, 8SMRRR-R, 8SSRFL-B, 8SSRFR-B, 8SSRRL-B, 8SSRRR-B, 8SMRFL-B, 8SMRFR-B, 8SMRRL-B, 8SMRRR-B]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.2, reason: "each digitised point against the simulated RMS at that speed (interpolated); the model-form allowance of the Table 3 RMS items"}
    notes: "panel (b) read as the rear-axle wheels; datasets named by the paper's case labels (parse with validate.reference.parse_case_label); the expected set is a guess from the nomenclature - use the legend's labels."
  - id: F17c.8dof.scr.dif_vs_speed
    source: {ref: "Fig. 17; Section 5.2", quote: "(caption of Fig. 17 lost) vehicle type or axle spacing (Fig. 15c vs. Fig. 17c and Fig. 16c vs. Fig. 18c) ... DIF of the internal and external girders as shown in Fig. 15c to Fig. 18c"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, girder_class: [external, internal]}
    quantity: dif.*
    x_quantity: speed_kmh
    unit: "1"
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F17c.8dof.scr.dif_vs_speed.csv, datasets: [8SS-E, 8SS-I, 8SM-E, 8SM-I]}
    scoring:
      rule: pointwise
      tolerance: {abs: 0.03, reason: "each digitised point against the simulated DIF at that speed; 0.03 is ~25 % of the mean dynamic increment (see Table 3 DIF items)"}
    notes: "datasets named by the paper's girder labels (e.g. '8 SM-E' = 8dof, SCR, medium span, external girder)."
  - id: F18a.8dof.uer.rms_vs_speed
    source: {ref: "Fig. 18; Section 5.2", quote: "Fig. 18 RMS and DIF variation according to vehicle speed (8 DOF, UER profile) ... RMS values ... as shown in Figs. 15a and b to Figs. 18a and b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: uer, bridge: [rigid, pc_18m, umeda_steel_40m], speeds_kmh: sweep, axle: front}
    quantity: rms_kN.*
    x_quantity: speed_kmh
    unit: kN
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F18a.8dof.uer.rms_vs_speed.csv, datasets: [8USFL-R, 8USFR-R, 8UMFL-R, 8UMFR-R, 8USFL-B, 8USFR-B, 8UMFL-B, 8UMFR-B]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.2, reason: "each digitised point against the simulated RMS at that speed (interpolated); the model-form allowance of the Table 3 RMS items"}
    notes: "panel (a) read as the front-axle wheels; datasets named by the paper's case labels (parse with validate.reference.parse_case_label); the expected set is a guess from the nomenclature - use the legend's labels."
  - id: F18b.8dof.uer.rms_vs_speed
    source: {ref: "Fig. 18; Section 5.2", quote: "Fig. 18 RMS and DIF variation according to vehicle speed (8 DOF, UER profile) ... RMS values ... as shown in Figs. 15a and b to Figs. 18a and b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: uer, bridge: [rigid, pc_18m, umeda_steel_40m], speeds_kmh: sweep, axle: rear}
    quantity: rms_kN.*
    x_quantity: speed_kmh
    unit: kN
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F18b.8dof.uer.rms_vs_speed.csv, datasets: [8USRFL-R, 8USRFR-R, 8USRRL-R, 8USRRR-R, 8UMRFL-R, 8UMRFR-R, 8UMRRL-R, 8UMRRR-R, 8USRFL-B, 8USRFR-B, 8USRRL-B, 8USRRR-B, 8UMRFL-B, 8UMRFR-B, 8UMRRL-B, 8UMRRR-B]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.2, reason: "each digitised point against the simulated RMS at that speed (interpolated); the model-form allowance of the Table 3 RMS items"}
    notes: "panel (b) read as the rear-axle wheels; datasets named by the paper's case labels (parse with validate.reference.parse_case_label); the expected set is a guess from the nomenclature - use the legend's labels."
  - id: F18c.8dof.uer.dif_vs_speed
    source: {ref: "Fig. 18; Section 5.2", quote: "Fig. 18 RMS and DIF variation according to vehicle speed (8 DOF, UER profile) ... DIF of the internal and external girders as shown in Fig. 15c to Fig. 18c"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, girder_class: [external, internal]}
    quantity: dif.*
    x_quantity: speed_kmh
    unit: "1"
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F18c.8dof.uer.dif_vs_speed.csv, datasets: [8US-E, 8US-I, 8UM-E, 8UM-I]}
    scoring:
      rule: pointwise
      tolerance: {abs: 0.03, reason: "each digitised point against the simulated DIF at that speed; 0.03 is ~25 % of the mean dynamic increment (see Table 3 DIF items)"}
    notes: "datasets named by the paper's girder labels (e.g. '8 UM-E' = 8dof, UER, medium span, external girder)."
