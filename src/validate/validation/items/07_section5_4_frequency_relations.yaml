# Section 5.4 "Frequency relations between dynamic wheel load, vehicle motion and bridge
# response" (Figs. 22-29, lost) and the matching parts of the Conclusions.
#
# Figs. 24-29: PSD curves of the dynamic wheel load and of the bridge response, 7-DOF truck,
# SCR and UER, v = 30, 50 and 70 km/h. Surviving captions: 26 (SCR, 50), 27 (UER, 50),
# 28 (SCR, 70), 29 (UER, 70); 24 and 25 are lost and read by the pattern as SCR and UER at
# 30 km/h. Which bridge, which wheel and which girder response are not said.
# Derived quantities of this part:
#   power.P_dyn_kN2      variance of P - P_static over the window, mean over the wheels [kN^2]
#                        (= the area under the wheel-load PSD)
#   power.w_dyn_m2       variance of the girders' midspan deflection minus its static part,
#                        mean over the girders [m^2]
#   power_fraction_11_16hz.P / .w   share of that variance between 11 and 16 Hz [1]
part: Section 5.4 - frequency relations, Figs. 22-29
defaults:
  role: validation
items:
  - id: S5.4.claim.wheel_bounce_freq_resemblance
    source: {ref: "Section 5.4; Figs. 22-23; Conclusion (4)", quote: "From these figures it can be seen that there exist strong resemblance between frequencies of dynamic wheel load, vehicle body motion (bounce motion at each axle) and bridge response."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.median_abs_rel_diff_wheel_vs_bounce
    value: 0.0
    unit: "1"
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "'strong resemblance': median over runs of |f_wheel - f_bounce| / f_bounce within 15 %, the frequency resolution of one-span records at 2.4-3.4 Hz"}
    notes: "f_wheel: dominant frequency of a wheel's dynamic load; f_bounce: dominant frequency of the body bounce (the paper: 'bounce motion at each axle') in the same run."
  - id: S5.4.claim.girder_wheel_freq_resemblance_uer
    source: {ref: "Section 5.4; Fig. 23; Conclusion (4)", quote: "strong resemblance between frequencies of dynamic wheel load, vehicle body motion ... and bridge response ... those dynamic features are dominated by vehicle's dynamic features in the case of running on relatively rough roadway"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.median_abs_rel_diff_girder_vs_wheel
    value: 0.0
    unit: "1"
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "as S5.4.claim.wheel_bounce_freq_resemblance; scored on UER only, since on SCR the paper says the bridge follows its own frequency"}
  - id: S5.4.claim.girder_freq_dispersion_scr_gt_uer
    source: {ref: "Section 5.4; Figs. 22-23", quote: "The histogram of frequencies of girder response when vehicle is running on SCR profile (Fig. 22) is dispersed wider than that of vehicle running on UER profile as shown in Fig. 23."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.std_girders
    expected: "spread of the girder dominant frequencies on SCR > on UER"
    operands:
      a: {quantity: domfreq_hz.std_girders, conditions: {road: scr}}
      b: {quantity: domfreq_hz.std_girders, conditions: {road: uer}}
    unit: Hz
    scoring:
      rule: comparison
      op: ">"
      margin: 0.25
      reason: "'dispersed wider': the standard deviation over runs and girders at least 25 % larger on SCR (relative margin) for full score"
  - id: F22.scr.freq_histograms
    source: {ref: "Fig. 22; Section 5.4", quote: "Fig. 22 Dominant frequency relations (Vehicle running on SCR profile) ... the bar graph expresses histogram"}
    kind: ANAL
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.hist_mean.*
    x_quantity: domfreq_hz
    unit: Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F22.scr.freq_histograms.csv, datasets: [wheel_load, bounce, girder], reducer: weighted_mean_x}
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "mean frequency of each histogram; frequency resolution of one-span records"}
    notes: "digitise each histogram as points (x = bin centre [Hz], y = count); the reference per dataset is the count-weighted mean frequency; the simulated value per channel is the mean dominant frequency of that signal over the runs."
  - id: F23.uer.freq_histograms
    source: {ref: "Fig. 23; Section 5.4", quote: "Fig. 23 Dominant frequency relations (Vehicle running on UER profile)"}
    kind: ANAL
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.hist_mean.*
    x_quantity: domfreq_hz
    unit: Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F23.uer.freq_histograms.csv, datasets: [wheel_load, bounce, girder], reducer: weighted_mean_x}
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "as F22"}
    notes: "as F22."
  - id: S5.4.7dof.wheel_psd_peak_hz
    source: {ref: "Section 5.4; Figs. 24-29", quote: "From the figures, it is possible to see that the dominant frequencies of the dynamic wheel load and bridge responses are located near 2.4 Hz."}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: domfreq_hz.median_all_wheels
    value: 2.4
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "'located near': frequency resolution of one-span records (see S5.3.7dof.wheel_domfreq_centre_hz)"}
  - id: S5.4.7dof.girder_psd_peak_hz
    source: {ref: "Section 5.4; Figs. 24-29", quote: "the dominant frequencies of the dynamic wheel load and bridge responses are located near 2.4 Hz"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: domfreq_hz.median_girders
    value: 2.4
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "as S5.4.7dof.wheel_psd_peak_hz"}
    notes: "note that Section 5.3 puts the short span's dominant frequency on SCR near 4 Hz; which bridge Figs. 24-29 show is not said."
  - id: S5.4.claim.psd_power_increases_with_speed.wheel.scr
    source: {ref: "Section 5.4; Figs. 24-29", quote: "From these PSD curves, it can be seen that the powers of the wheel load and bridge response are increasing according to vehicle speed."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: power.P_dyn_kN2
    x_quantity: speed_kmh
    expected: increasing
    unit: kN^2
    scoring:
      rule: trend
      statistic: spearman
      full_strength: 1.0
      reason: "'increasing according to vehicle speed' over three speeds: only a monotone increase (rho = 1) scores 1; one inversion (rho = 0.5) scores 0.5"
    notes: "the power of a PSD is the variance of the signal (wheel load); see the file header."
  - id: S5.4.claim.psd_power_increases_with_speed.girder.scr
    source: {ref: "Section 5.4; Figs. 24-29", quote: "From these PSD curves, it can be seen that the powers of the wheel load and bridge response are increasing according to vehicle speed."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: power.w_dyn_m2
    x_quantity: speed_kmh
    expected: increasing
    unit: m^2
    scoring:
      rule: trend
      statistic: spearman
      full_strength: 1.0
      reason: "'increasing according to vehicle speed' over three speeds: only a monotone increase (rho = 1) scores 1; one inversion (rho = 0.5) scores 0.5"
    notes: "the power of a PSD is the variance of the signal (bridge response); see the file header."
  - id: S5.4.claim.psd_power_increases_with_speed.wheel.uer
    source: {ref: "Section 5.4; Figs. 24-29", quote: "From these PSD curves, it can be seen that the powers of the wheel load and bridge response are increasing according to vehicle speed."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: power.P_dyn_kN2
    x_quantity: speed_kmh
    expected: increasing
    unit: kN^2
    scoring:
      rule: trend
      statistic: spearman
      full_strength: 1.0
      reason: "'increasing according to vehicle speed' over three speeds: only a monotone increase (rho = 1) scores 1; one inversion (rho = 0.5) scores 0.5"
    notes: "the power of a PSD is the variance of the signal (wheel load); see the file header."
  - id: S5.4.claim.psd_power_increases_with_speed.girder.uer
    source: {ref: "Section 5.4; Figs. 24-29", quote: "From these PSD curves, it can be seen that the powers of the wheel load and bridge response are increasing according to vehicle speed."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: power.w_dyn_m2
    x_quantity: speed_kmh
    expected: increasing
    unit: m^2
    scoring:
      rule: trend
      statistic: spearman
      full_strength: 1.0
      reason: "'increasing according to vehicle speed' over three speeds: only a monotone increase (rho = 1) scores 1; one inversion (rho = 0.5) scores 0.5"
    notes: "the power of a PSD is the variance of the signal (bridge response); see the file header."
  - id: S5.4.claim.psd_power_uer_gt_scr.wheel
    source: {ref: "Section 5.4; Figs. 24-29", quote: "Moreover, those powers of PSD curves increase notably due to roadway roughness conditions."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: power.P_dyn_kN2
    expected: "power on UER > power on SCR at the same speeds"
    operands:
      a: {quantity: power.P_dyn_kN2, conditions: {road: uer}}
      b: {quantity: power.P_dyn_kN2, conditions: {road: scr}}
    unit: kN^2
    scoring:
      rule: comparison
      op: ">"
      margin: 0.5
      reason: "'increase notably': UER's power at least twice SCR's (relative margin 0.5) for full score"
  - id: S5.4.claim.psd_power_uer_gt_scr.girder
    source: {ref: "Section 5.4; Figs. 24-29", quote: "Moreover, those powers of PSD curves increase notably due to roadway roughness conditions."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: power.w_dyn_m2
    expected: "power on UER > power on SCR at the same speeds"
    operands:
      a: {quantity: power.w_dyn_m2, conditions: {road: uer}}
      b: {quantity: power.w_dyn_m2, conditions: {road: scr}}
    unit: m^2
    scoring:
      rule: comparison
      op: ">"
      margin: 0.5
      reason: "'increase notably': UER's power at least twice SCR's (relative margin 0.5) for full score"
  - id: S5.4.claim.hop_peak_grows_with_speed.wheel
    source: {ref: "Section 5.4; Figs. 24-29; Conclusion (5)", quote: "Moreover, the peaks of PSD curves of the wheel loads and bridge responses near 14 Hz become apparent with increasing speed. It means that those parallel hop motions with relatively high frequency can affect dynamic wheel loads and bridge responses with increasing speed."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: power_fraction_11_16hz.P
    x_quantity: speed_kmh
    expected: increasing
    unit: "1"
    tags: [reading]
    scoring:
      rule: trend
      statistic: spearman
      full_strength: 1.0
      reason: "'become apparent with increasing speed': the share of the power between 11 and 16 Hz rises monotonically over 30, 50, 70 km/h for full score"
    notes: "the 11-16 Hz band covers Table 4's 7-DOF axle modes (11.8-14.5 Hz); an eigen-analysis of Table 2 puts the rear-axle modes near 12 Hz and the front-axle ones near 22 Hz (see 06_section5_3_frequencies.yaml), outside the band."
  - id: S5.4.claim.hop_peak_grows_with_speed.girder
    source: {ref: "Section 5.4; Figs. 24-29; Conclusion (5)", quote: "Moreover, the peaks of PSD curves of the wheel loads and bridge responses near 14 Hz become apparent with increasing speed. It means that those parallel hop motions with relatively high frequency can affect dynamic wheel loads and bridge responses with increasing speed."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: power_fraction_11_16hz.w
    x_quantity: speed_kmh
    expected: increasing
    unit: "1"
    tags: [reading]
    scoring:
      rule: trend
      statistic: spearman
      full_strength: 1.0
      reason: "'become apparent with increasing speed': the share of the power between 11 and 16 Hz rises monotonically over 30, 50, 70 km/h for full score"
    notes: "the 11-16 Hz band covers Table 4's 7-DOF axle modes (11.8-14.5 Hz); an eigen-analysis of Table 2 puts the rear-axle modes near 12 Hz and the front-axle ones near 22 Hz (see 06_section5_3_frequencies.yaml), outside the band."
  - id: S5.4.claim.8dof_tendencies_similar.power_increases_with_speed
    source: {ref: Section 5.4, quote: "In the case of 8 DOF vehicle system, the tendencies are similar with 7 DOF, so that those PSD curves for"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: power.P_dyn_kN2
    x_quantity: speed_kmh
    expected: increasing
    unit: kN^2
    scoring:
      rule: trend
      statistic: spearman
      full_strength: 1.0
      reason: "the 7-DOF PSD claims hold for the 8-DOF truck too: its wheel-load power increases monotonically over 30, 50, 70 km/h (rho = 1 scores 1)"
    notes: "the sentence is cut off in the surviving text; the tendencies it refers to are those of Figs. 24-29 (power growing with speed and with roughness)."
  - id: S5.4.claim.8dof_tendencies_similar.power_uer_gt_scr
    source: {ref: Section 5.4, quote: "In the case of 8 DOF vehicle system, the tendencies are similar with 7 DOF"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30, 50, 70]}
    quantity: power.P_dyn_kN2
    expected: "wheel-load power of the 8-DOF truck on UER > on SCR"
    operands:
      a: {quantity: power.P_dyn_kN2, conditions: {road: uer}}
      b: {quantity: power.P_dyn_kN2, conditions: {road: scr}}
    unit: kN^2
    scoring:
      rule: comparison
      op: ">"
      margin: 0.25
      reason: "as S5.4.claim.psd_power_uer_gt_scr.wheel, for the 8-DOF truck"
  - id: S5.4.claim.vehicle_dominates_rough_fast.rough_fast_vs_smooth_slow
    source: {ref: "Section 5.4", quote: "it is possible to conclude that the dynamic features of bridge responses can be more easily dominated by dynamic characteristics of vehicle system while vehicle running on rough roadway with high speed than running on smooth roadway with low speed."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m]}
    quantity: domfreq_hz.median_abs_rel_diff_girder_vs_wheel
    expected: "girder and wheel-load dominant frequencies closer on UER at 70-100 km/h than on SCR at 10-30 km/h"
    operands:
      a: {quantity: domfreq_hz.median_abs_rel_diff_girder_vs_wheel, conditions: {road: scr, speeds_kmh: [10, 20, 30]}}
      b: {quantity: domfreq_hz.median_abs_rel_diff_girder_vs_wheel, conditions: {road: uer, speeds_kmh: [70, 80, 90, 100]}}
    unit: "1"
    tags: [reading]
    scoring:
      rule: comparison
      op: ">"
      margin: 0.1
      scale: abs
      reason: "'more easily dominated by the vehicle': the relative distance between the girders' and the wheel loads' dominant frequencies is smaller (by 0.1 for full score) for rough and fast than for smooth and slow; 'rough' = UER, 'smooth' = SCR, 'high' = 70-100 km/h, 'low' = 10-30 km/h (the bounds are a reading)"
  - id: S5.4.claim.vehicle_dominates_rough_fast.rough_vs_smooth
    source: {ref: "Section 5.4", quote: "more easily dominated by dynamic characteristics of vehicle system while vehicle running on rough roadway ... than running on smooth roadway"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.median_abs_rel_diff_girder_vs_wheel
    expected: "girder and wheel-load dominant frequencies closer on UER than on SCR (all speeds)"
    operands:
      a: {quantity: domfreq_hz.median_abs_rel_diff_girder_vs_wheel, conditions: {road: scr}}
      b: {quantity: domfreq_hz.median_abs_rel_diff_girder_vs_wheel, conditions: {road: uer}}
    unit: "1"
    tags: [reading]
    scoring: {rule: comparison, op: ">", margin: 0.1, scale: abs, reason: "the roughness half of the statement alone"}
  - id: S5.4.claim.vehicle_dominates_rough_fast.fast_vs_slow
    source: {ref: "Section 5.4", quote: "more easily dominated by dynamic characteristics of vehicle system while vehicle running ... with high speed than ... with low speed"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], bridge: [pc_18m, umeda_steel_40m]}
    quantity: domfreq_hz.median_abs_rel_diff_girder_vs_wheel
    expected: "girder and wheel-load dominant frequencies closer at 70-100 km/h than at 10-30 km/h (both roads)"
    operands:
      a: {quantity: domfreq_hz.median_abs_rel_diff_girder_vs_wheel, conditions: {speeds_kmh: [10, 20, 30]}}
      b: {quantity: domfreq_hz.median_abs_rel_diff_girder_vs_wheel, conditions: {speeds_kmh: [70, 80, 90, 100]}}
    unit: "1"
    tags: [reading]
    scoring: {rule: comparison, op: ">", margin: 0.1, scale: abs, reason: "the speed half of the statement alone"}
  - id: F24.7dof.scr.v30.wheel_psd
    source: {ref: "Fig. 24; Section 5.4", quote: "(caption of Fig. 24 lost) Figs. 24-29 which show PSD curves of dynamic wheel load and bridge response while 7 DOF vehicle running on SCR and UER profile with different speeds of v=30 km/hr, v=50 km/hr and 70 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30]}
    quantity: psd_kN2_hz.*
    x_quantity: freq_hz
    unit: kN^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F24.7dof.scr.v30.wheel_psd.csv, datasets: [FL, FR, RL, RR]}
    scoring:
      rule: curve_log_error
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades over the common band; 0.3 decade = a factor 2 in power"}
    notes: "dataset per wheel shown (which wheels the figure shows is not said)."
  - id: F24.7dof.scr.v30.girder_psd
    source: {ref: "Fig. 24; Section 5.4", quote: "(caption of Fig. 24 lost) Figs. 24-29 which show PSD curves of dynamic wheel load and bridge response while 7 DOF vehicle running on SCR and UER profile with different speeds of v=30 km/hr, v=50 km/hr and 70 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30]}
    quantity: psd_w_m2_hz.*
    x_quantity: freq_hz
    unit: m^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F24.7dof.scr.v30.girder_psd.csv, datasets: [G1]}
    scoring:
      rule: curve_log_error
      normalise: peak
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades after dividing each by its peak (the bridge response's quantity and unit are not printed: shape only); 0.3 decade = a factor 2"}
    notes: "dataset per girder (G1 ... Gn) as the figure shows; the response may be deflection, strain or acceleration - shape only."
  - id: F25.7dof.uer.v30.wheel_psd
    source: {ref: "Fig. 25; Section 5.4", quote: "(caption of Fig. 25 lost) Figs. 24-29 which show PSD curves of dynamic wheel load and bridge response while 7 DOF vehicle running on SCR and UER profile with different speeds of v=30 km/hr, v=50 km/hr and 70 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30]}
    quantity: psd_kN2_hz.*
    x_quantity: freq_hz
    unit: kN^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F25.7dof.uer.v30.wheel_psd.csv, datasets: [FL, FR, RL, RR]}
    scoring:
      rule: curve_log_error
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades over the common band; 0.3 decade = a factor 2 in power"}
    notes: "dataset per wheel shown (which wheels the figure shows is not said)."
  - id: F25.7dof.uer.v30.girder_psd
    source: {ref: "Fig. 25; Section 5.4", quote: "(caption of Fig. 25 lost) Figs. 24-29 which show PSD curves of dynamic wheel load and bridge response while 7 DOF vehicle running on SCR and UER profile with different speeds of v=30 km/hr, v=50 km/hr and 70 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [30]}
    quantity: psd_w_m2_hz.*
    x_quantity: freq_hz
    unit: m^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F25.7dof.uer.v30.girder_psd.csv, datasets: [G1]}
    scoring:
      rule: curve_log_error
      normalise: peak
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades after dividing each by its peak (the bridge response's quantity and unit are not printed: shape only); 0.3 decade = a factor 2"}
    notes: "dataset per girder (G1 ... Gn) as the figure shows; the response may be deflection, strain or acceleration - shape only."
  - id: F26.7dof.scr.v50.wheel_psd
    source: {ref: "Fig. 26; Section 5.4", quote: "Fig. 26 PSD curves; 7 DOF vehicle running on SCR profile at v=50 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [50]}
    quantity: psd_kN2_hz.*
    x_quantity: freq_hz
    unit: kN^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F26.7dof.scr.v50.wheel_psd.csv, datasets: [FL, FR, RL, RR]}
    scoring:
      rule: curve_log_error
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades over the common band; 0.3 decade = a factor 2 in power"}
    notes: "dataset per wheel shown (which wheels the figure shows is not said)."
  - id: F26.7dof.scr.v50.girder_psd
    source: {ref: "Fig. 26; Section 5.4", quote: "Fig. 26 PSD curves; 7 DOF vehicle running on SCR profile at v=50 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [50]}
    quantity: psd_w_m2_hz.*
    x_quantity: freq_hz
    unit: m^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F26.7dof.scr.v50.girder_psd.csv, datasets: [G1]}
    scoring:
      rule: curve_log_error
      normalise: peak
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades after dividing each by its peak (the bridge response's quantity and unit are not printed: shape only); 0.3 decade = a factor 2"}
    notes: "dataset per girder (G1 ... Gn) as the figure shows; the response may be deflection, strain or acceleration - shape only."
  - id: F27.7dof.uer.v50.wheel_psd
    source: {ref: "Fig. 27; Section 5.4", quote: "Fig. 27 PSD curves; 7 DOF vehicle running on UER profile at v=50 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [50]}
    quantity: psd_kN2_hz.*
    x_quantity: freq_hz
    unit: kN^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F27.7dof.uer.v50.wheel_psd.csv, datasets: [FL, FR, RL, RR]}
    scoring:
      rule: curve_log_error
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades over the common band; 0.3 decade = a factor 2 in power"}
    notes: "dataset per wheel shown (which wheels the figure shows is not said)."
  - id: F27.7dof.uer.v50.girder_psd
    source: {ref: "Fig. 27; Section 5.4", quote: "Fig. 27 PSD curves; 7 DOF vehicle running on UER profile at v=50 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [50]}
    quantity: psd_w_m2_hz.*
    x_quantity: freq_hz
    unit: m^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F27.7dof.uer.v50.girder_psd.csv, datasets: [G1]}
    scoring:
      rule: curve_log_error
      normalise: peak
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades after dividing each by its peak (the bridge response's quantity and unit are not printed: shape only); 0.3 decade = a factor 2"}
    notes: "dataset per girder (G1 ... Gn) as the figure shows; the response may be deflection, strain or acceleration - shape only."
  - id: F28.7dof.scr.v70.wheel_psd
    source: {ref: "Fig. 28; Section 5.4", quote: "Fig. 28 PSD curves; 7 DOF vehicle running on SCR profile at v=70 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [70]}
    quantity: psd_kN2_hz.*
    x_quantity: freq_hz
    unit: kN^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F28.7dof.scr.v70.wheel_psd.csv, datasets: [FL, FR, RL, RR]}
    scoring:
      rule: curve_log_error
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades over the common band; 0.3 decade = a factor 2 in power"}
    notes: "dataset per wheel shown (which wheels the figure shows is not said)."
  - id: F28.7dof.scr.v70.girder_psd
    source: {ref: "Fig. 28; Section 5.4", quote: "Fig. 28 PSD curves; 7 DOF vehicle running on SCR profile at v=70 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [70]}
    quantity: psd_w_m2_hz.*
    x_quantity: freq_hz
    unit: m^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F28.7dof.scr.v70.girder_psd.csv, datasets: [G1]}
    scoring:
      rule: curve_log_error
      normalise: peak
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades after dividing each by its peak (the bridge response's quantity and unit are not printed: shape only); 0.3 decade = a factor 2"}
    notes: "dataset per girder (G1 ... Gn) as the figure shows; the response may be deflection, strain or acceleration - shape only."
  - id: F29.7dof.uer.v70.wheel_psd
    source: {ref: "Fig. 29; Section 5.4", quote: "Fig. 29 PSD curves; 7 DOF vehicle running on UER profile at v=70 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [70]}
    quantity: psd_kN2_hz.*
    x_quantity: freq_hz
    unit: kN^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F29.7dof.uer.v70.wheel_psd.csv, datasets: [FL, FR, RL, RR]}
    scoring:
      rule: curve_log_error
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades over the common band; 0.3 decade = a factor 2 in power"}
    notes: "dataset per wheel shown (which wheels the figure shows is not said)."
  - id: F29.7dof.uer.v70.girder_psd
    source: {ref: "Fig. 29; Section 5.4", quote: "Fig. 29 PSD curves; 7 DOF vehicle running on UER profile at v=70 km/hr"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: [70]}
    quantity: psd_w_m2_hz.*
    x_quantity: freq_hz
    unit: m^2/Hz
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F29.7dof.uer.v70.girder_psd.csv, datasets: [G1]}
    scoring:
      rule: curve_log_error
      normalise: peak
      tolerance: {abs: 0.3, reason: "RMS of log10(simulated/digitised PSD) in decades after dividing each by its peak (the bridge response's quantity and unit are not printed: shape only); 0.3 decade = a factor 2"}
    notes: "dataset per girder (G1 ... Gn) as the figure shows; the response may be deflection, strain or acceleration - shape only."
