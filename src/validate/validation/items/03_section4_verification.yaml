# Section 4 "Verification of the analytical models" and the road-profile figures of Section 3
# (Figs. 5-8): the two experiments (TNO: 7-DOF truck on the SCR road; Umeda: 8-DOF truck on the
# Umeda Entrance steel bridge with the UER road) and the figures that compared them with the
# paper's simulation. The figures are lost: their items point at digitised files.
#
# Time-history and profile items against a synthetic stand-in road: a stand-in matches the
# measured profile in level only, never in phase, so a time-history rating (ISO/TS 18571) of a
# stand-in run against Figs. 9-11 measures little. Those items become meaningful when the
# measured profiles themselves are digitised (Figs. 5, 6) and run as `road=file`.
part: Section 4 - verification against the TNO and Umeda experiments
defaults:
  role: validation
items:
  # ------------------------------------------------------------------ test conditions
  - id: S4.tno.speed_1_kmh
    source: {ref: Section 4, quote: "the intentioned vehicle speeds were 65 km/hr, 75 km/hr and 85 km/hr but these speeds were measured as 64.96 km/hr, 75.68 km/hr and 82.73 km/hr respectively"}
    kind: EXP
    conditions: {study: tno_test, vehicle: tno_7dof, road: scr, bridge: rigid}
    quantity: speed_kmh
    value: 64.96
    unit: km/h
    resolution: 0.01
    tags: [condition]
    scoring: {rule: scalar, tolerance: {resolution_multiple: 0.5, reason: "a test condition: the run must use the measured speed to the printed 0.01 km/h"}}
    maps_to: [speed_kmh]
    notes: "intended 65 km/h. The TNO test (Road-Vehicles Research Institute) also measured the SCR profile."
  - id: S4.tno.speed_2_kmh
    source: {ref: Section 4, quote: "the intentioned vehicle speeds were 65 km/hr, 75 km/hr and 85 km/hr but these speeds were measured as 64.96 km/hr, 75.68 km/hr and 82.73 km/hr respectively"}
    kind: EXP
    conditions: {study: tno_test, vehicle: tno_7dof, road: scr, bridge: rigid}
    quantity: speed_kmh
    value: 75.68
    unit: km/h
    resolution: 0.01
    tags: [condition]
    scoring: {rule: scalar, tolerance: {resolution_multiple: 0.5, reason: "a test condition: the run must use the measured speed to the printed 0.01 km/h"}}
    maps_to: [speed_kmh]
    notes: "intended 75 km/h."
  - id: S4.tno.speed_3_kmh
    source: {ref: "Section 4; Fig. 9", quote: "measured as 64.96 km/hr, 75.68 km/hr and 82.73 km/hr respectively ... Fig. 9 Typical time histories of 7 DOF vehicle dynamic wheel load at v = 82.73 km/hr"}
    kind: EXP
    conditions: {study: tno_test, vehicle: tno_7dof, road: scr, bridge: rigid}
    quantity: speed_kmh
    value: 82.73
    unit: km/h
    resolution: 0.01
    tags: [condition]
    scoring: {rule: scalar, tolerance: {resolution_multiple: 0.5, reason: "a test condition: the run must use the measured speed to the printed 0.01 km/h"}}
    maps_to: [speed_kmh]
    notes: "intended 85 km/h; the speed of the Fig. 9 time histories."
  - id: S4.umeda.speed_1_kmh
    source: {ref: "Section 4; Fig. 10", quote: "The intentioned vehicle speeds during the experiment were 10 km/hr, 20 km/hr and 30 km/hr, but the measured speeds were 17.1 km/hr, 22.0 km/hr and 31.7 km/hr, respectively."}
    kind: EXP
    conditions: {study: umeda_test, vehicle: dump_8dof, road: uer, bridge: umeda_steel_40m}
    quantity: speed_kmh
    value: 17.1
    unit: km/h
    resolution: 0.1
    tags: [condition]
    scoring: {rule: scalar, tolerance: {resolution_multiple: 0.5, reason: "a test condition: the run must use the measured speed to the printed 0.1 km/h"}}
    maps_to: [speed_kmh]
    notes: "intended 10 km/h, measured 17.1 km/h (as printed, a 71 % overshoot); the speed of Fig. 10."
  - id: S4.umeda.speed_2_kmh
    source: {ref: Section 4, quote: "the measured speeds were 17.1 km/hr, 22.0 km/hr and 31.7 km/hr, respectively"}
    kind: EXP
    conditions: {study: umeda_test, vehicle: dump_8dof, road: uer, bridge: umeda_steel_40m}
    quantity: speed_kmh
    value: 22.0
    unit: km/h
    resolution: 0.1
    tags: [condition]
    scoring: {rule: scalar, tolerance: {resolution_multiple: 0.5, reason: "a test condition: the run must use the measured speed to the printed 0.1 km/h"}}
    maps_to: [speed_kmh]
    notes: "intended 20 km/h."
  - id: S4.umeda.speed_3_kmh
    source: {ref: Section 4, quote: "the measured speeds were 17.1 km/hr, 22.0 km/hr and 31.7 km/hr, respectively"}
    kind: EXP
    conditions: {study: umeda_test, vehicle: dump_8dof, road: uer, bridge: umeda_steel_40m}
    quantity: speed_kmh
    value: 31.7
    unit: km/h
    resolution: 0.1
    tags: [condition]
    scoring: {rule: scalar, tolerance: {resolution_multiple: 0.5, reason: "a test condition: the run must use the measured speed to the printed 0.1 km/h"}}
    maps_to: [speed_kmh]
    notes: "intended 30 km/h."
  # ------------------------------------------------------------------ road profiles (Figs. 5-8)
  - id: F05.scr.profile_rms_mm
    source: {ref: "Fig. 5; Section 3", quote: "Fig. 5 Smooth Canadian Roadway profile (SCR profile) ... The measured roadway profiles shown in Fig. 5 and Fig. 6 are used in analysis"}
    kind: EXP
    conditions: {study: model, road: scr}
    quantity: road_elevation_rms_mm.*
    x_quantity: x_m
    unit: mm
    x_unit: m
    tags: [figure, road_input]
    figure_data: {file: F05.scr.profile_rms_mm.csv, datasets: [left, right], reducer: rms_y}
    scoring:
      rule: scalar
      tolerance: {rel: 0.2, reason: "elevation RMS of a stand-in against the measured track over the same length; 20 % is about the spread of the RMS of one 40-m record of a random w = 2 profile between seeds, on top of which the seed rule applies"}
    notes: >-
      digitise the left and right wheel tracks as datasets 'left' and 'right' (elevation vs
      distance). The reference is the RMS of each track after removing its mean; the simulated
      value per channel is the stand-in's elevation RMS over the same x range. Better use of a
      digitised Fig. 5: run it as the measured road (`road=file`), which removes the stand-in.
  - id: F06.uer.profile_rms_mm
    source: {ref: "Fig. 6; Section 3", quote: "Fig. 6 Umeda Entrance Roadway profile (UER profile)"}
    kind: EXP
    conditions: {study: model, road: uer}
    quantity: road_elevation_rms_mm.*
    x_quantity: x_m
    unit: mm
    x_unit: m
    tags: [figure, road_input]
    figure_data: {file: F06.uer.profile_rms_mm.csv, datasets: [left, right], reducer: rms_y}
    scoring:
      rule: scalar
      tolerance: {rel: 0.2, reason: "as Fig. 5: seed spread of the RMS of one record of a random profile"}
    notes: "as Fig. 5. The UER profile is the surface of the Umeda Entrance Bridge test; a digitised copy run as `road=file` would make the Umeda time-history items meaningful."
  - id: F07.scr.psd
    source: {ref: "Fig. 7; Section 3", quote: "Fig. 7 PSD curves of SCR profile ... categorized as 'very smooth' or 'smooth' by comparison of power spectral density (PSD) curves"}
    kind: EXP
    conditions: {study: model, road: scr}
    quantity: road_psd_m3.*
    x_quantity: n_cycle_per_m
    unit: m^3
    x_unit: cycle/m
    tags: [figure]
    figure_data: {file: F07.scr.psd.csv, datasets: [left, right]}
    scoring:
      rule: curve_log_error
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/measured PSD) in decades; 0.3 decade is a factor 2, half an ISO class (classes are a factor 4 apart)"}
    notes: "digitise on the figure's log-log axes; ISO class boundary lines in the figure may be digitised as extra datasets (e.g. 'ISO very smooth'), which are not scored."
  - id: F08.uer.psd
    source: {ref: "Fig. 8; Section 3", quote: "Fig. 8 PSD curves of UER profile"}
    kind: EXP
    conditions: {study: model, road: uer}
    quantity: road_psd_m3.*
    x_quantity: n_cycle_per_m
    unit: m^3
    x_unit: cycle/m
    tags: [figure]
    figure_data: {file: F08.uer.psd.csv, datasets: [left, right]}
    scoring:
      rule: curve_log_error
      tolerance: {abs: 0.3, reason: "as Fig. 7: a factor 2 in PSD, half an ISO class"}
    notes: "as Fig. 7."
  # ------------------------------------------------------------------ TNO test (7 DOF, SCR, rigid)
  - id: F09.tno.wheel_load.exp
    source: {ref: "Fig. 9; Section 4", quote: "Fig. 9 Typical time histories of 7 DOF vehicle dynamic wheel load at v = 82.73 km/hr ... It is possible to see the agreement between analysis and experiment by comparing time histories"}
    kind: EXP
    conditions: {study: tno_test, vehicle: tno_7dof, road: scr, bridge: rigid, speeds_kmh: [82.73], wheel: [FL, FR, RL, RR]}
    quantity: P_kN.*
    x_quantity: t_s
    unit: kN
    x_unit: s
    tags: [figure, time_history]
    figure_data: {file: F09.tno.wheel_load.exp.csv, datasets: [FL, FR, RL, RR]}
    scoring:
      rule: curve_iso18571
      reason: "ISO/TS 18571 rating of each wheel's time history (the standard's own grades: > 0.94 excellent, > 0.8 good, > 0.58 fair); item score = mean over the wheels digitised"
    notes: >-
      the measured curves (EXP) of Fig. 9, one dataset per wheel. Whether the figure plots the
      total load P or the dynamic part P - P_static is unknown: say so in the sidecar
      (y_quantity: P or P_dyn); the simulated channel must match. The time origin of the figure
      is arbitrary; the ISO phase rating tolerates shifts up to 20 % of the record.
  - id: F09.tno.wheel_load.anal
    source: {ref: "Fig. 9; Section 4", quote: "Fig. 9 Typical time histories of 7 DOF vehicle dynamic wheel load at v = 82.73 km/hr"}
    kind: ANAL
    conditions: {study: tno_test, vehicle: tno_7dof, road: scr, bridge: rigid, speeds_kmh: [82.73], wheel: [FL, FR, RL, RR]}
    quantity: P_kN.*
    x_quantity: t_s
    unit: kN
    x_unit: s
    tags: [figure, time_history]
    figure_data: {file: F09.tno.wheel_load.anal.csv, datasets: [FL, FR, RL, RR]}
    scoring:
      rule: curve_iso18571
      reason: "as F09.tno.wheel_load.exp, against the paper's simulated curves (same model, measured road)"
    notes: "the paper's simulation (ANAL) of Fig. 9."
  - id: F12a.tno.rms_kN.exp_mean
    source: {ref: "Fig. 12; Section 4", quote: "the validity of the analytical results is also verified by comparing the RMS values and dominant frequencies of dynamic wheel loads with experimental ones for 7 DOF vehicle model as summarized in Fig. 12. The r in the figures indicates co-relation coefficient."}
    kind: EXP
    conditions: {study: tno_test, vehicle: tno_7dof, road: scr, bridge: rigid, speeds_kmh: [64.96, 75.68, 82.73], wheel: [FL, FR, RL, RR]}
    quantity: rms_kN.mean_all_wheels
    x_quantity: rms_kN.exp
    unit: kN
    x_unit: kN
    tags: [figure]
    figure_data: {file: F12a.tno.rms_kN.csv, reducer: mean_x}
    scoring:
      rule: scalar
      tolerance: {rel: 0.2, reason: "as the Table 3 RMS items: a stand-in road matched in level only (model-form allowance); the seed rule adds the sampling spread"}
    notes: >-
      Fig. 12(a) is read as a scatter of ANAL (y) against EXP (x) RMS, one point per wheel and
      speed (12 points). Digitise the points (x = EXP, y = ANAL); the reference is the mean of x
      (measured), the simulated value the mean RMS of the dynamic wheel load over the four wheels
      and three speeds. The printed r (EXP vs ANAL) belongs in the sidecar's notes; pairing our
      runs with individual points needs point labels the lost figure may not have had.
  - id: F12a.tno.rms_kN.anal_mean
    source: {ref: "Fig. 12; Section 4", quote: "comparing the RMS values ... of dynamic wheel loads with experimental ones for 7 DOF vehicle model as summarized in Fig. 12"}
    kind: ANAL
    conditions: {study: tno_test, vehicle: tno_7dof, road: scr, bridge: rigid, speeds_kmh: [64.96, 75.68, 82.73], wheel: [FL, FR, RL, RR]}
    quantity: rms_kN.mean_all_wheels
    x_quantity: rms_kN.exp
    unit: kN
    x_unit: kN
    tags: [figure]
    figure_data: {file: F12a.tno.rms_kN.csv, reducer: mean_y}
    scoring:
      rule: scalar
      tolerance: {rel: 0.2, reason: "as F12a.tno.rms_kN.exp_mean"}
    notes: "same file as the EXP item; the reference is the mean of y (the paper's simulation)."
  - id: F12b.tno.domfreq_hz.exp_mean
    source: {ref: "Fig. 12; Section 4", quote: "comparing the RMS values and dominant frequencies of dynamic wheel loads with experimental ones for 7 DOF vehicle model as summarized in Fig. 12"}
    kind: EXP
    conditions: {study: tno_test, vehicle: tno_7dof, road: scr, bridge: rigid, speeds_kmh: [64.96, 75.68, 82.73], wheel: [FL, FR, RL, RR]}
    quantity: domfreq_hz.mean_all_wheels
    x_quantity: domfreq_hz.exp
    unit: Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F12b.tno.domfreq_hz.csv, reducer: mean_x}
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "a dominant frequency of a 1-4 s record is resolved to 0.25-1 Hz (1/T), 10-40 % at 2.4 Hz; 15 % is the middle of that"}
    notes: "Fig. 12(b): dominant frequencies, ANAL (y) vs EXP (x), one point per wheel and speed; reference = mean of x."
  - id: F12b.tno.domfreq_hz.anal_mean
    source: {ref: "Fig. 12; Section 4", quote: "comparing the RMS values and dominant frequencies of dynamic wheel loads with experimental ones ... Fig. 12"}
    kind: ANAL
    conditions: {study: tno_test, vehicle: tno_7dof, road: scr, bridge: rigid, speeds_kmh: [64.96, 75.68, 82.73], wheel: [FL, FR, RL, RR]}
    quantity: domfreq_hz.mean_all_wheels
    x_quantity: domfreq_hz.exp
    unit: Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F12b.tno.domfreq_hz.csv, reducer: mean_y}
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "as F12b.tno.domfreq_hz.exp_mean"}
    notes: "same file as the EXP item; reference = mean of y."
  - id: F12a.tno.rms_kN.corr_exp
    source: {ref: "Fig. 12; Section 4", quote: "comparing the RMS values and dominant frequencies of dynamic wheel loads with experimental ones for 7 DOF vehicle model as summarized in Fig. 12. The r in the figures indicates co-relation coefficient."}
    kind: EXP
    conditions: {study: tno_test, vehicle: tno_7dof, road: scr, bridge: rigid, speeds_kmh: [64.96, 75.68, 82.73], wheel: [FL, FR, RL, RR]}
    quantity: corr.rms_kN.exp_vs_sim
    x_quantity: rms_kN.exp
    unit: "1"
    x_unit: kN
    tags: [figure]
    figure_data: {file: F12a.tno.rms_kN.csv, reducer: pearson_xy}
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "as the Table 3 correlations: the sampling standard error of a Pearson r over 12 points, (1 - r^2)/sqrt(n - 1), is 0.05-0.2 for r = 0.6-0.9"}
    notes: >-
      The r printed in Fig. 12(a), EXP against the paper's simulation (ANAL): the reference is
      the Pearson r of the digitised points (x = EXP, y = ANAL; the same file as the means
      above). Ours is the r between the same EXP points and our simulation at the same wheel
      and speed (mean over seeds), which needs each point's wheel and speed: digitise each
      point as its own dataset named `<wheel>@<speed km/h>` (e.g. `FL@64.96`). The text does
      not print the r values, so until the figure is digitised this item has no reference data.
  - id: F12b.tno.domfreq_hz.corr_exp
    source: {ref: "Fig. 12; Section 4", quote: "comparing the RMS values and dominant frequencies of dynamic wheel loads with experimental ones for 7 DOF vehicle model as summarized in Fig. 12. The r in the figures indicates co-relation coefficient."}
    kind: EXP
    conditions: {study: tno_test, vehicle: tno_7dof, road: scr, bridge: rigid, speeds_kmh: [64.96, 75.68, 82.73], wheel: [FL, FR, RL, RR]}
    quantity: corr.domfreq_hz.exp_vs_sim
    x_quantity: domfreq_hz.exp
    unit: "1"
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F12b.tno.domfreq_hz.csv, reducer: pearson_xy}
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "as F12a.tno.rms_kN.corr_exp"}
    notes: "Fig. 12(b)'s r (dominant frequencies), formed as F12a.tno.rms_kN.corr_exp."
  # ------------------------------------------------------------------ Umeda test (8 DOF, UER, steel bridge)
  - id: F10.umeda.acc.exp
    source: {ref: "Fig. 10; Section 4", quote: "Fig. 10 shows typical time histories of analytical and experimental results of 8 DOF vehicle running on the steel bridge with UER profile ... Fig. 10 Typical time histories of 8 DOF vehicle acceleration at v=17.1 km/hr"}
    kind: EXP
    conditions: {study: umeda_test, vehicle: dump_8dof, road: uer, bridge: umeda_steel_40m, speeds_kmh: [17.1]}
    quantity: acc_m_s2.*
    x_quantity: t_s
    unit: m/s^2
    x_unit: s
    tags: [figure, time_history]
    figure_data: {file: F10.umeda.acc.exp.csv, datasets: [bounce, front_hop, rear_hop]}
    scoring:
      rule: curve_iso18571
      reason: "ISO/TS 18571 rating per accelerometer channel; item score = mean over channels digitised"
    notes: >-
      accelerometers were on the body and the axles (Section 4); the panels are lost, so the
      dataset names are the DOF whose acceleration each sensor reads (time-series column
      acc_<dof>): bounce (body), front_hop, rear_hop as guesses to confirm when digitising. If the
      axis is in gal or g, say so in the sidecar (x_unit/y_unit).
  - id: F10.umeda.acc.anal
    source: {ref: "Fig. 10; Section 4", quote: "Fig. 10 Typical time histories of 8 DOF vehicle acceleration at v=17.1 km/hr"}
    kind: ANAL
    conditions: {study: umeda_test, vehicle: dump_8dof, road: uer, bridge: umeda_steel_40m, speeds_kmh: [17.1]}
    quantity: acc_m_s2.*
    x_quantity: t_s
    unit: m/s^2
    x_unit: s
    tags: [figure, time_history]
    figure_data: {file: F10.umeda.acc.anal.csv, datasets: [bounce, front_hop, rear_hop]}
    scoring:
      rule: curve_iso18571
      reason: "as F10.umeda.acc.exp, against the paper's simulated curves"
    notes: "the paper's simulation of Fig. 10."
  - id: F11.umeda.girder_strain.exp
    source: {ref: "Fig. 11; Section 4", quote: "Fig. 11 shows typical time histories of strain response of the steel bridge at external girders."}
    kind: EXP
    conditions: {study: umeda_test, vehicle: dump_8dof, road: uer, bridge: umeda_steel_40m, girder_class: external}
    quantity: strain.*
    x_quantity: t_s
    unit: microstrain
    x_unit: s
    tags: [figure, time_history]
    figure_data: {file: F11.umeda.girder_strain.exp.csv, datasets: [G1, Gn]}
    scoring:
      rule: curve_iso18571
      normalise: peak
      reason: >-
        ISO/TS 18571 rating of shape: both curves are divided by their own peak |y| first,
        because the simulation outputs midspan deflection, not strain (docs/architecture.md, File contract), and the
        section modulus that converts one into the other is not in the paper
    notes: >-
      datasets per external girder: G1 (left) and Gn (the last girder of the preset). The speed
      is not printed ('typical'); probably 17.1 km/h like Fig. 10 (an assumption to confirm).
      Midspan strain of a girder is proportional to its midspan bending moment; using the
      midspan deflection w_<girder>_m as its shape is the approximation this item accepts.
  - id: F11.umeda.girder_strain.anal
    source: {ref: "Fig. 11; Section 4", quote: "Fig. 11 Typical time histories of the steel girder bridge response due to 8 DOF vehicle running"}
    kind: ANAL
    conditions: {study: umeda_test, vehicle: dump_8dof, road: uer, bridge: umeda_steel_40m, girder_class: external}
    quantity: strain.*
    x_quantity: t_s
    unit: microstrain
    x_unit: s
    tags: [figure, time_history]
    figure_data: {file: F11.umeda.girder_strain.anal.csv, datasets: [G1, Gn]}
    scoring:
      rule: curve_iso18571
      normalise: peak
      reason: "as F11.umeda.girder_strain.exp (shape only)"
    notes: "the paper's simulation of Fig. 11."
  - id: F13a.umeda.domfreq_hz.exp_mean
    source: {ref: "Fig. 13; Section 4", quote: "dominant frequencies of acceleration (Fig. 13a), which are taken from accelerometers equipped at vehicle body and axle, are compared with those of analytical results"}
    kind: EXP
    conditions: {study: umeda_test, vehicle: dump_8dof, road: uer, bridge: umeda_steel_40m, speeds_kmh: [17.1, 22.0, 31.7]}
    quantity: domfreq_hz.mean_accelerometers
    x_quantity: domfreq_hz.exp
    unit: Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F13a.umeda.domfreq_hz.csv, reducer: mean_x}
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "frequency resolution of short records (see F12b)"}
    notes: >-
      Fig. 13(a) read as a scatter (x = EXP, y = ANAL) of the dominant frequencies of the
      accelerometer signals (body and axles) over the three speeds; a bar chart is digitised the
      same way, one (EXP, ANAL) pair per sensor. The simulated value is the mean dominant
      frequency of acc_<dof> over the same sensors and speeds.
  - id: F13a.umeda.domfreq_hz.anal_mean
    source: {ref: "Fig. 13; Section 4", quote: "dominant frequencies of acceleration (Fig. 13a) ... are compared with those of analytical results"}
    kind: ANAL
    conditions: {study: umeda_test, vehicle: dump_8dof, road: uer, bridge: umeda_steel_40m, speeds_kmh: [17.1, 22.0, 31.7]}
    quantity: domfreq_hz.mean_accelerometers
    x_quantity: domfreq_hz.exp
    unit: Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F13a.umeda.domfreq_hz.csv, reducer: mean_y}
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "as F13a.umeda.domfreq_hz.exp_mean"}
    notes: "same file; reference = mean of y (the paper's simulation)."
  - id: F13b.umeda.dif.exp_mean
    source: {ref: "Fig. 13; Section 4", quote: "By using dynamic increment factor (DIF) (Kawatani et al. 1993), comparative studies for bridge responses are carried out as shown in Fig. 13b. From those summarized results, it is possible to read the good agreement."}
    kind: EXP
    conditions: {study: umeda_test, vehicle: dump_8dof, road: uer, bridge: umeda_steel_40m, speeds_kmh: [17.1, 22.0, 31.7]}
    quantity: dif.mean
    x_quantity: dif.exp
    unit: "1"
    x_unit: "1"
    tags: [figure]
    figure_data: {file: F13b.umeda.dif.csv, reducer: mean_x}
    scoring:
      rule: scalar
      tolerance: {abs: 0.03, reason: "DIF is scored on its increment: 0.03 is about 25 % of the paper's mean dynamic increment (0.13, Table 3); a relative error on DIF itself would hide a 100 % error in the increment"}
    notes: "Fig. 13(b): DIF, x = EXP, y = ANAL, one point per girder (and speed); the simulated value is the mean DIF over the same girders and speeds."
  - id: F13b.umeda.dif.anal_mean
    source: {ref: "Fig. 13; Section 4", quote: "comparative studies for bridge responses are carried out as shown in Fig. 13b"}
    kind: ANAL
    conditions: {study: umeda_test, vehicle: dump_8dof, road: uer, bridge: umeda_steel_40m, speeds_kmh: [17.1, 22.0, 31.7]}
    quantity: dif.mean
    x_quantity: dif.exp
    unit: "1"
    x_unit: "1"
    tags: [figure]
    figure_data: {file: F13b.umeda.dif.csv, reducer: mean_y}
    scoring:
      rule: scalar
      tolerance: {abs: 0.03, reason: "as F13b.umeda.dif.exp_mean"}
    notes: "same file; reference = mean of y."
