# Section 5.1 "RMS values and dominant frequencies of the dynamic wheel loads of the vehicles
# running on rigid surface and bridge" (parametric study, the paper's simulation: ANAL).
#
# THE 0.6 / 0.62 kN CONFLICT (docs/architecture.md, Validation). The text prints, for the 7-DOF truck, mean RMS
# 0.6 kN on the rigid surface and 0.62 kN on the bridge (8-DOF: 0.62 and 0.64 kN), and then
# concludes "RMS values of vehicle passing over the rigid surface are a little greater than RMS
# values of vehicle running on the bridge" (also Conclusion (2)). The numbers as printed say the
# opposite. They are kept as printed in four value items; the conclusion is scored on its own by
# two comparison claims; neither is adjusted to agree with the other.
# Cross-check with Table 3 (arithmetic, not a resolution): Table 3 correlates RMS with DIF, so
# its runs are bridge runs; its 7-DOF column gives (0.370 + 0.831)/2 = 0.600 kN and its 8-DOF
# column (0.542 + 0.696)/2 = 0.619 kN, i.e. the values the text assigns to the RIGID surface.
# Swapping the text's "respectively" (bridge 0.60/0.62, rigid 0.62/0.64) would make the numbers,
# Table 3 and the conclusion agree; the paper does not say so.
#
# Sweep: the parametric study's speeds are not printed (Figs. 15-21 are lost; Figs. 24-29 use
# 30, 50 and 70 km/h; Section 5.3 mentions low speeds). `speeds_kmh: sweep` means the speed
# sweep of the `parametric` case, whatever the case defines. Rigid-surface runs use the span
# lengths as running distance (run_m 18.8 and 40.4 m, the 'S'/'M' of the case labels).
part: Section 5.1 - rigid surface vs bridge
defaults:
  role: validation
items:
  - id: S5.1.rms_mean_7dof_rigid_kN
    source: {ref: Section 5.1, quote: "The mean RMS values at front and rear wheels of 7 DOF system running on rigid surface and bridge are 0.6 kN and 0.62 kN, respectively."}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: rigid, run_m: [18.8, 40.4], speeds_kmh: sweep, wheel: [FL, FR, RL, RR]}
    quantity: rms_kN.mean_all_wheels
    value: 0.6
    unit: kN
    resolution: 0.1
    tags: [known_inconsistency]
    scoring:
      rule: scalar
      tolerance:
        rel: 0.2
        reason: >-
          printed to 0.1 kN (+-8 %); the 20 % is the model-form allowance for stand-in roads
          matched in level only (one calibrated Gd(n0), w = 2 shape, coherence model) - see the
          Table 3 RMS items; the seed rule adds the sampling spread on top
    notes: "mean over the four wheels, both roads, both running distances and the sweep. Kept as printed; see the file header for the conflict with the conclusion and with Table 3."
  - id: S5.1.rms_mean_7dof_bridge_kN
    source: {ref: Section 5.1, quote: "The mean RMS values at front and rear wheels of 7 DOF system running on rigid surface and bridge are 0.6 kN and 0.62 kN, respectively."}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, wheel: [FL, FR, RL, RR]}
    quantity: rms_kN.mean_all_wheels
    value: 0.62
    unit: kN
    resolution: 0.01
    tags: [known_inconsistency]
    scoring:
      rule: scalar
      tolerance: {rel: 0.2, reason: "model-form allowance as S5.1.rms_mean_7dof_rigid_kN (print resolution 0.005 kN, <1 %)"}
    notes: "kept as printed; Table 3's 7-DOF column (bridge runs) averages 0.600 kN, the text's rigid value (file header)."
  - id: S5.1.rms_mean_8dof_rigid_kN
    source: {ref: Section 5.1, quote: "For 8 DOF vehicle system running on rigid surface and bridge, those are 0.62 kN and 0.64 kN, respectively."}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: rigid, run_m: [18.8, 40.4], speeds_kmh: sweep, wheel: [FL, FR, RFL, RFR, RRL, RRR]}
    quantity: rms_kN.mean_all_wheels
    value: 0.62
    unit: kN
    resolution: 0.01
    tags: [known_inconsistency]
    scoring:
      rule: scalar
      tolerance: {rel: 0.2, reason: "model-form allowance as S5.1.rms_mean_7dof_rigid_kN"}
    notes: "'at front and rear wheels': read as the mean over all six wheels. Table 3's 8-DOF column (bridge runs) averages (0.542 + 0.696)/2 = 0.619 kN, equal to this rigid value."
  - id: S5.1.rms_mean_8dof_bridge_kN
    source: {ref: Section 5.1, quote: "For 8 DOF vehicle system running on rigid surface and bridge, those are 0.62 kN and 0.64 kN, respectively."}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, wheel: [FL, FR, RFL, RFR, RRL, RRR]}
    quantity: rms_kN.mean_all_wheels
    value: 0.64
    unit: kN
    resolution: 0.01
    tags: [known_inconsistency]
    scoring:
      rule: scalar
      tolerance: {rel: 0.2, reason: "model-form allowance as S5.1.rms_mean_7dof_rigid_kN"}
    notes: "kept as printed (file header)."
  - id: S5.1.claim.rigid_rms_gt_bridge.7dof
    source: {ref: "Section 5.1; Conclusion (2)", quote: "it can be concluded that RMS values of vehicle passing over the rigid surface are a little greater than RMS values of vehicle running on the bridge"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], speeds_kmh: sweep}
    quantity: rms_kN.mean_all_wheels
    expected: "mean RMS on the rigid surface > mean RMS on the bridges (a little)"
    operands:
      a: {quantity: rms_kN.mean_all_wheels, conditions: {bridge: rigid, run_m: [18.8, 40.4]}}
      b: {quantity: rms_kN.mean_all_wheels, conditions: {bridge: [pc_18m, umeda_steel_40m]}}
    unit: kN
    tags: [known_inconsistency]
    scoring:
      rule: comparison
      op: ">"
      margin: 0.02
      reason: >-
        'a little greater': full score once rigid exceeds bridge by 2 % of the larger (the two
        printed means differ by 3 %), 0.5 when equal, 0 when bridge exceeds rigid by 2 %
    notes: "scored separately from the printed 0.6/0.62 kN, which contradict it (file header). The paper's reason: on a rigid surface the input is the roughness itself, not roughness minus bridge deflection."
  - id: S5.1.claim.rigid_rms_gt_bridge.8dof
    source: {ref: "Section 5.1; Conclusion (2)", quote: "RMS values of vehicle passing over the rigid surface are a little greater than RMS values of vehicle running on the bridge"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], speeds_kmh: sweep}
    quantity: rms_kN.mean_all_wheels
    expected: "mean RMS on the rigid surface > mean RMS on the bridges (a little)"
    operands:
      a: {quantity: rms_kN.mean_all_wheels, conditions: {bridge: rigid, run_m: [18.8, 40.4]}}
      b: {quantity: rms_kN.mean_all_wheels, conditions: {bridge: [pc_18m, umeda_steel_40m]}}
    unit: kN
    tags: [known_inconsistency]
    scoring:
      rule: comparison
      op: ">"
      margin: 0.02
      reason: "as the 7-DOF claim"
    notes: "scored separately from the printed 0.62/0.64 kN (file header)."
  - id: S5.1.claim.rms_rigid_bridge_correlated.7dof
    source: {ref: "Section 5.1; Fig. 14", quote: "The difference of RMS values of the dynamic wheel load between vehicle running on the bridge and the rigid surface is not clear as shown in Figs. 14a and b, that is there exists strong co-relations. ... Fig. 14a indicates the case when 7 DOF vehicle system is running on SCR and UER profile."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], speeds_kmh: sweep}
    quantity: rms_kN.bridge
    x_quantity: rms_kN.rigid
    expected: increasing
    unit: kN
    scoring:
      rule: trend
      statistic: pearson
      full_strength: 0.8
      reason: >-
        'strong co-relations' between the RMS of the same wheel, road, speed and running
        distance on the bridge (y) and on the rigid surface (x): Pearson r >= 0.8 scores 1,
        falling linearly to 0 at r = 0
    notes: "one pair per (wheel, road, speed, span); the bridge of a pair is the span whose length is the rigid run's running distance."
  - id: S5.1.claim.rms_rigid_bridge_correlated.8dof
    source: {ref: "Section 5.1; Fig. 14", quote: "there exists strong co-relations ... The co-relation of 8 DOF vehicle system running on SCR and UER profile is shown in Fig. 14b."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], speeds_kmh: sweep}
    quantity: rms_kN.bridge
    x_quantity: rms_kN.rigid
    expected: increasing
    unit: kN
    scoring:
      rule: trend
      statistic: pearson
      full_strength: 0.8
      reason: "as the 7-DOF claim"
    notes: "as the 7-DOF claim, six wheels."
  - id: S5.1.claim.domfreq_rigid_bridge_close
    source: {ref: "Section 5.1; Fig. 14", quote: "It can also be seen that there are little dominant frequency differences between vehicle running on rigid surface and bridge as shown in Fig. 14c."}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: domfreq_hz.mean_abs_rel_diff_bridge_vs_rigid
    value: 0.0
    unit: "1"
    scoring:
      rule: scalar
      tolerance:
        abs: 0.1
        reason: >-
          'little differences' read as a mean |f_bridge - f_rigid| / f_rigid of at most 10 %
          over matched (wheel, road, speed, span) pairs; a one-span record resolves 0.25-1 Hz,
          so differences below 10 % at 2.4-3.4 Hz are within one frequency bin
    notes: "the simulated value is a mean relative difference (dimensionless, >= 0)."
  - id: F14a.7dof.rms_rigid_vs_bridge
    source: {ref: "Fig. 14; Section 5.1", quote: "Fig. 14 Relationship between vehicle running on rigid surface and bridge (dynamic wheel loads) ... Fig. 14a indicates the case when 7 DOF vehicle system is running on SCR and UER profile"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], speeds_kmh: sweep}
    quantity: corr.rms_kN.rigid_vs_bridge
    x_quantity: rms_kN.rigid
    unit: "1"
    x_unit: kN
    tags: [figure]
    figure_data: {file: F14a.7dof.rms_rigid_vs_bridge.csv, reducer: pearson_xy}
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "sampling standard error of a Pearson r over some 20-50 points, (1 - r^2)/sqrt(n - 1), is 0.05-0.15 for r = 0.6-0.9"}
    notes: "digitise the scatter (x = rigid, y = bridge RMS [kN]); the reference is the Pearson r of the points, the simulated value the r of the matched pairs (as S5.1.claim.rms_rigid_bridge_correlated.7dof)."
  - id: F14b.8dof.rms_rigid_vs_bridge
    source: {ref: "Fig. 14; Section 5.1", quote: "The co-relation of 8 DOF vehicle system running on SCR and UER profile is shown in Fig. 14b."}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], speeds_kmh: sweep}
    quantity: corr.rms_kN.rigid_vs_bridge
    x_quantity: rms_kN.rigid
    unit: "1"
    x_unit: kN
    tags: [figure]
    figure_data: {file: F14b.8dof.rms_rigid_vs_bridge.csv, reducer: pearson_xy}
    scoring:
      rule: scalar
      tolerance: {abs: 0.15, reason: "as F14a"}
    notes: "as F14a, 8-DOF truck."
  - id: F14c.domfreq_rigid_vs_bridge
    source: {ref: "Fig. 14; Section 5.1", quote: "there are little dominant frequency differences between vehicle running on rigid surface and bridge as shown in Fig. 14c"}
    kind: ANAL
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: [scr, uer], speeds_kmh: sweep}
    quantity: domfreq_hz.mean_abs_rel_diff_bridge_vs_rigid
    x_quantity: domfreq_hz.rigid
    unit: "1"
    x_unit: Hz
    tags: [figure]
    figure_data: {file: F14c.domfreq_rigid_vs_bridge.csv, reducer: mean_abs_rel_diff_xy}
    scoring:
      rule: scalar
      tolerance: {abs: 0.05, reason: "absolute tolerance on a mean relative difference; half the 'little difference' bound of S5.1.claim.domfreq_rigid_bridge_close"}
    notes: "digitise the scatter (x = rigid, y = bridge dominant frequency [Hz]); reference = mean |y - x|/|x| of the points."
