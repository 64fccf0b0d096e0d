# Section 5.3 "Vehicle speed effects to dominant frequencies of dynamic wheel loads and bridge
# responses": Table 4, the frequencies stated in the text, and Figs. 19-21 (lost).
#
# TABLE 4 vs AN EIGEN-ANALYSIS OF TABLE 2 (docs/architecture.md, Models: "Table 4's axle frequencies do not
# all match an eigen-analysis of Table 2"). For reference while reading scores, a standalone
# undamped eigen-analysis of Eqs. (5)-(15) with Table 2 read per side (made for this catalogue;
# the project's own figure is `vehicle_freq_hz.*` from vbisim) gives:
#   7 DOF: 1.92 Hz (bounce 61 % / pitch 35 %), 2.41 (roll), 3.07 (pitch 59 % / bounce 34 %),
#          12.06 (rear tramp), 12.15 (rear hop), 22.19 (front tramp), 22.69 (front hop)
#   8 DOF: 3.37 (pitch), 3.37 (roll), 3.37 (bounce), 18.17 (windup), 21.90 (front tramp),
#          22.01 (front hop), 22.36 (rear tramp), 22.38 (rear hop)
# against Table 4's 7 DOF 2.4 / 2.4 / 1.5 / 11.8 / 12.3 / 13.9 / - / 14.5 and 8 DOF 3.4 / 3.6 /
# 3.5 / 17.3 / 13.9 / 18.8 / 17.1 / 18.3 Hz. The 8-DOF body modes agree within 1-7 %, the axle
# modes of both trucks and the 7-DOF body modes do not: expect those items to score 0 and report
# it; never alter Table 2 to fit Table 4. Table 4 calls its values "typical dominant
# frequencies", probably PSD peaks of simulated motions rather than eigenvalues - a different
# estimator, which the tolerance below does not cover.
part: Section 5.3 - dominant frequencies, Table 4
defaults:
  role: validation
items:
  # ---- Table 4, 7 DOF
  - id: T4.7dof.bounce_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 7 DOF, bounce: 2.4 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_freq_hz.bounce
    value: 2.4
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
    notes: "the text says 'about 2.34 Hz' for the same mode (S5.3.7dof.bounce_hz_text)."
  - id: T4.7dof.pitch_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 7 DOF, pitching: 2.4 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_freq_hz.pitch
    value: 2.4
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.7dof.roll_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 7 DOF, rolling: 1.5 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_freq_hz.roll
    value: 1.5
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.7dof.front_hop_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 7 DOF, front axle parallel hop: 11.8 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_freq_hz.front_hop
    value: 11.8
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.7dof.front_tramp_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 7 DOF, front axle tramp: 12.3 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_freq_hz.front_tramp
    value: 12.3
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.7dof.rear_hop_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 7 DOF, rear axle parallel hop: 13.9 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_freq_hz.rear_hop
    value: 13.9
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.7dof.rear_tramp_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 7 DOF, rear axle tramp: 14.5 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_freq_hz.rear_tramp
    value: 14.5
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
    notes: "Table 4 prints '-' for the 7-DOF wind up (no tandem): not an item."
  # ---- Table 4, 8 DOF
  - id: T4.8dof.bounce_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 8 DOF, bounce: 3.4 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_freq_hz.bounce
    value: 3.4
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.8dof.pitch_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 8 DOF, pitching: 3.6 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_freq_hz.pitch
    value: 3.6
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.8dof.roll_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 8 DOF, rolling: 3.5 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_freq_hz.roll
    value: 3.5
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.8dof.front_hop_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 8 DOF, front axle parallel hop: 17.3 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_freq_hz.front_hop
    value: 17.3
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.8dof.front_tramp_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 8 DOF, front axle tramp: 13.9 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_freq_hz.front_tramp
    value: 13.9
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.8dof.rear_hop_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 8 DOF, rear axle parallel hop: 18.8 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_freq_hz.rear_hop
    value: 18.8
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.8dof.rear_windup_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 8 DOF, rear axle wind up: 17.1 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_freq_hz.rear_windup
    value: 17.1
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  - id: T4.8dof.rear_tramp_hz
    source: {ref: Table 4, quote: "Typical dominant frequencies of vehicle motion, 8 DOF, rear axle tramp: 18.3 Hz"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_freq_hz.rear_tramp
    value: 18.3
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance:
        rel: 0.03
        reason: >-
          printed to 0.1 Hz (2 % at 2.4 Hz, < 0.5 % above 10 Hz) plus the gap between an undamped
          eigenfrequency and a damped response peak (sqrt(1 - zeta^2) >= 0.97 for zeta <= 0.25)
  # ------------------------------------------------------------------ text
  - id: S5.3.7dof.bounce_hz_text
    source: {ref: Section 5.3, quote: "As summarized in Table 4, the dominant frequencies of the bounce motion at each vehicle system are about 2.34 Hz and 3.4 Hz respectively"}
    kind: MODEL
    conditions: {study: model, vehicle: tno_7dof}
    quantity: vehicle_freq_hz.bounce
    value: 2.34
    unit: Hz
    resolution: 0.01
    tags: [known_inconsistency]
    scoring:
      rule: scalar
      tolerance: {rel: 0.03, reason: "as the Table 4 items (damped peak vs eigenfrequency)"}
    notes: >-
      KNOWN INCONSISTENCY: 'as summarized in Table 4', but Table 4 prints 2.4 Hz; 2.34 Hz is also
      the medium-span bridge's first frequency (Section 3), a likely mix-up. Kept as printed; the
      two items both score 1 only for a simulated bounce frequency between 2.33 and 2.41 Hz.
  - id: S5.3.8dof.bounce_hz_text
    source: {ref: Section 5.3, quote: "the dominant frequencies of the bounce motion at each vehicle system are about 2.34 Hz and 3.4 Hz respectively"}
    kind: MODEL
    conditions: {study: model, vehicle: dump_8dof}
    quantity: vehicle_freq_hz.bounce
    value: 3.4
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance: {rel: 0.03, reason: "as the Table 4 items"}
    notes: "agrees with Table 4 (3.4 Hz)."
  - id: S5.3.7dof.wheel_domfreq_centre_hz
    source: {ref: "Section 5.3; Fig. 19", quote: "From the figures, it can be seen that the dominant frequencies of dynamic wheel loads of the 7 DOF and 8 DOF vehicles are centered around 2.4 Hz and 3.4 Hz, respectively."}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, wheel: [FL, FR, RL, RR]}
    quantity: domfreq_hz.median_all_wheels
    value: 2.4
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "'centered around': the median over wheels, roads and speeds; a one-span record resolves 0.25-1 Hz (1/T), 10-40 % at 2.4 Hz, and 15 % is the middle of that"}
    notes: "Figs. 19-20 show the dominant frequencies against speed; whether they are bridge or rigid runs is not said (bridge runs assumed, as the rest of Section 5.3)."
  - id: S5.3.8dof.wheel_domfreq_centre_hz
    source: {ref: "Section 5.3; Fig. 20", quote: "the dominant frequencies of dynamic wheel loads of the 7 DOF and 8 DOF vehicles are centered around 2.4 Hz and 3.4 Hz, respectively"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, wheel: [FL, FR, RFL, RFR, RRL, RRR]}
    quantity: domfreq_hz.median_all_wheels
    value: 3.4
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "as the 7-DOF item"}
  - id: S5.3.7dof.scr.wheel_domfreq_range_hz
    source: {ref: "Section 5.3; Fig. 19", quote: "in the case of vehicle running on SCR profile, the dominant frequencies are scattered between 0.8 Hz and 3 Hz in 7 DOF vehicle system as shown in Fig. 19a"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, wheel: [FL, FR, RL, RR]}
    quantity: domfreq_hz.all_wheels
    range: [0.8, 3.0]
    unit: Hz
    resolution: 0.1
    scoring:
      rule: range_set
      widen: 0.1
      reason: >-
        every simulated dominant frequency (all wheels, speeds, bridges) is scored against the
        stated band widened by 0.1 Hz (the printed step); the item score is the mean over the
        values, each falling to 0 half a band width outside
  - id: S5.3.7dof.uer.wheel_domfreq_range_hz
    source: {ref: "Section 5.3; Fig. 19", quote: "those frequencies are fluctuated between 1.5 Hz and 2.5 Hz in the case of vehicle running UER profile which have relatively worse surface condition than SCR profile as shown in Fig. 19b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, wheel: [FL, FR, RL, RR]}
    quantity: domfreq_hz.all_wheels
    range: [1.5, 2.5]
    unit: Hz
    resolution: 0.1
    scoring: {rule: range_set, widen: 0.1, reason: "as S5.3.7dof.scr.wheel_domfreq_range_hz"}
  - id: S5.3.8dof.scr.wheel_domfreq_range_hz
    source: {ref: "Section 5.3; Fig. 20", quote: "Those frequency variations of 8 DOF vehicle system running on the SCR profile (Fig. 20a) are scattered between 0.8 Hz and 4 Hz"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, wheel: [FL, FR, RFL, RFR, RRL, RRR]}
    quantity: domfreq_hz.all_wheels
    range: [0.8, 4.0]
    unit: Hz
    resolution: 0.1
    scoring: {rule: range_set, widen: 0.1, reason: "as S5.3.7dof.scr.wheel_domfreq_range_hz"}
  - id: S5.3.8dof.uer.wheel_domfreq_range_hz
    source: {ref: "Section 5.3; Fig. 20", quote: "and between 2 Hz and 4 Hz while the vehicle running on the UER profile as shown in Fig. 20b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep, wheel: [FL, FR, RFL, RFR, RRL, RRR]}
    quantity: domfreq_hz.all_wheels
    range: [2.0, 4.0]
    unit: Hz
    resolution: 1
    scoring: {rule: range_set, widen: 0.1, reason: "as S5.3.7dof.scr.wheel_domfreq_range_hz"}
  - id: S5.3.claim.low_wheel_domfreq_at_low_speed_scr
    source: {ref: "Section 5.3; Figs. 19-20", quote: "One of the reasons that relatively low dominant frequency like 0.8 Hz is shown at low speed may be that the vehicle's dynamic wheel load is not fully activated by smooth roadway roughness input at low speed"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: [tno_7dof, dump_8dof], road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.median_all_wheels
    x_quantity: speed_kmh
    expected: increasing
    unit: Hz
    scoring:
      rule: trend
      statistic: spearman
      full_strength: 0.5
      reason: "low frequencies at low speed = the wheel-load dominant frequency rises with speed on SCR; Spearman rho >= 0.5 scores 1"
    notes: "one point per (vehicle, speed): the median over the wheels; both trucks pooled."
  - id: S5.3.claim.bridge_domfreq_increases_with_speed.pc_18m
    source: {ref: "Section 5.3; Fig. 21", quote: "The effect of vehicle speed to dominant frequency of bridge is described in Fig. 21, which shows that the dominant frequencies have tendency to increase according to vehicle speeds."}
    kind: CLAIM
    conditions: {study: parametric, bridge: pc_18m, vehicle: tno_7dof, road: [scr, uer], speeds_kmh: sweep}
    quantity: domfreq_hz.median_girders
    x_quantity: speed_kmh
    expected: increasing
    unit: Hz
    scoring: {rule: trend, statistic: spearman, full_strength: 0.5, reason: "'tendency to increase': Spearman rho >= 0.5 over the sweep scores 1"}
    notes: "Fig. 21's vehicle is inferred from the text (bridge frequencies 'similar with vehicle's dominant frequency' 2.4 Hz = 7 DOF); the case may pool both trucks."
  - id: S5.3.claim.bridge_domfreq_increases_with_speed.umeda_steel_40m
    source: {ref: "Section 5.3; Fig. 21", quote: "the dominant frequencies have tendency to increase according to vehicle speeds"}
    kind: CLAIM
    conditions: {study: parametric, bridge: umeda_steel_40m, vehicle: tno_7dof, road: [scr, uer], speeds_kmh: sweep}
    quantity: domfreq_hz.median_girders
    x_quantity: speed_kmh
    expected: increasing
    unit: Hz
    scoring: {rule: trend, statistic: spearman, full_strength: 0.5, reason: "as the short-span claim"}
  - id: S5.3.pc_18m.scr.bridge_domfreq_hz
    source: {ref: "Section 5.3; Fig. 21", quote: "dominant frequencies of short span bridge with fundamental natural frequency of 4.69 Hz due to vehicle running on SCR profile have tendency to fluctuate around 4 Hz"}
    kind: ANAL
    conditions: {study: parametric, bridge: pc_18m, vehicle: tno_7dof, road: scr, speeds_kmh: sweep}
    quantity: domfreq_hz.median_girders
    value: 4
    unit: Hz
    resolution: 1
    scoring:
      rule: scalar
      tolerance: {rel: 0.125, reason: "printed to 1 Hz ('around 4 Hz'): half a printed step is 0.5 Hz = 12.5 %"}
    notes: "vehicle inferred (7 DOF); see S5.3.claim.bridge_domfreq_increases_with_speed.pc_18m."
  - id: S5.3.pc_18m.uer.bridge_domfreq_hz
    source: {ref: "Section 5.3; Fig. 21", quote: "those dominant frequencies of the short span bridge with UER profile are scattered around 2.4 Hz, which is similar with vehicle's dominant frequency"}
    kind: ANAL
    conditions: {study: parametric, bridge: pc_18m, vehicle: tno_7dof, road: uer, speeds_kmh: sweep}
    quantity: domfreq_hz.median_girders
    value: 2.4
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "'scattered around': frequency resolution of one-span records (see S5.3.7dof.wheel_domfreq_centre_hz)"}
  - id: S5.3.7dof.uer.bridge_domfreq_near_bounce_hz
    source: {ref: "Section 5.3; Fig. 21", quote: "the dominant frequencies of the bridges are scattered near dominant frequency of bounce motion of the 7 and 8 DOF vehicle systems, that is near 2.4 Hz and 3.4 Hz, except the vehicle running on SCR profile"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.median_girders
    value: 2.4
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "as S5.3.pc_18m.uer.bridge_domfreq_hz"}
    notes: "both bridges; on the medium span 2.34 Hz (its f1) and 2.4 Hz cannot be told apart, so only the short span tests the claim."
  - id: S5.3.8dof.uer.bridge_domfreq_near_bounce_hz
    source: {ref: "Section 5.3; Fig. 21", quote: "scattered near dominant frequency of bounce motion of the 7 and 8 DOF vehicle systems, that is near 2.4 Hz and 3.4 Hz, except the vehicle running on SCR profile"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.median_girders
    value: 3.4
    unit: Hz
    resolution: 0.1
    scoring:
      rule: scalar
      tolerance: {rel: 0.15, reason: "as S5.3.pc_18m.uer.bridge_domfreq_hz"}
  - id: S5.3.claim.bridge_follows_own_frequency_on_scr
    source: {ref: "Section 5.3; Section 5.4; Conclusion (4)", quote: "dynamic features of bridge response are dominated by natural frequency of bridge or bridge stiffness itself in the case of vehicle running on very smooth roadway"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: pc_18m, speeds_kmh: sweep}
    quantity: domfreq_hz.median_girders
    expected: "on SCR the girder dominant frequency is closer (relatively) to the bridge's f1 than to the vehicle bounce frequency"
    operands:
      a: {quantity: "|domfreq_hz.median_girders - vehicle bounce frequency| / bounce frequency"}
      b: {quantity: "|domfreq_hz.median_girders - bridge_freq_hz.1| / bridge_freq_hz.1"}
    unit: "1"
    scoring:
      rule: comparison
      op: ">"
      margin: 0.1
      scale: abs
      reason: "relative distances (dimensionless): full score when the distance to the bounce frequency exceeds the distance to f1 by 0.1; testable only where f1 and the bounce frequency differ (short span: 4.69 vs 2.4 Hz)"
  - id: S5.3.claim.bridge_follows_vehicle_on_uer
    source: {ref: "Section 5.3; Conclusion (4)", quote: "dynamic characteristic of bridges is dominated by dynamic feature of the vehicle motion or dynamic wheel loads when vehicle is running on the poor roadway"}
    kind: CLAIM
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: pc_18m, speeds_kmh: sweep}
    quantity: domfreq_hz.median_girders
    expected: "on UER the girder dominant frequency is closer (relatively) to the vehicle bounce frequency than to the bridge's f1"
    operands:
      a: {quantity: "|domfreq_hz.median_girders - bridge_freq_hz.1| / bridge_freq_hz.1"}
      b: {quantity: "|domfreq_hz.median_girders - vehicle bounce frequency| / bounce frequency"}
    unit: "1"
    scoring:
      rule: comparison
      op: ">"
      margin: 0.1
      scale: abs
      reason: "mirror of S5.3.claim.bridge_follows_own_frequency_on_scr"
  # ------------------------------------------------------------------ Figs. 19-21 (lost)
  - id: F19a.7dof.scr.wheel_domfreq_vs_speed
    source: {ref: "Fig. 19; Section 5.3", quote: "Fig. 19 Dominant frequency variation of 7 DOF vehicle system according to vehicle speed ... scattered between 0.8 Hz and 3 Hz in 7 DOF vehicle system as shown in Fig. 19a"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.*
    x_quantity: speed_kmh
    unit: Hz
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F19a.7dof.scr.wheel_domfreq_vs_speed.csv, datasets: [FL, FR, RL, RR]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.15, reason: "frequency resolution of one-span records (see S5.3.7dof.wheel_domfreq_centre_hz)"}
    notes: "datasets per wheel, or the paper's case labels if the legend uses them."
  - id: F19b.7dof.uer.wheel_domfreq_vs_speed
    source: {ref: "Fig. 19; Section 5.3", quote: "those frequencies are fluctuated between 1.5 Hz and 2.5 Hz in the case of vehicle running UER profile ... as shown in Fig. 19b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.*
    x_quantity: speed_kmh
    unit: Hz
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F19b.7dof.uer.wheel_domfreq_vs_speed.csv, datasets: [FL, FR, RL, RR]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.15, reason: "as F19a"}
  - id: F20a.8dof.scr.wheel_domfreq_vs_speed
    source: {ref: "Fig. 20; Section 5.3", quote: "Fig. 20 Dominant frequency variation of 8 DOF vehicle system according to vehicle speed ... 8 DOF vehicle system running on the SCR profile (Fig. 20a)"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: scr, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.*
    x_quantity: speed_kmh
    unit: Hz
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F20a.8dof.scr.wheel_domfreq_vs_speed.csv, datasets: [FL, FR, RFL, RFR, RRL, RRR]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.15, reason: "as F19a"}
  - id: F20b.8dof.uer.wheel_domfreq_vs_speed
    source: {ref: "Fig. 20; Section 5.3", quote: "between 2 Hz and 4 Hz while the vehicle running on the UER profile as shown in Fig. 20b"}
    kind: ANAL
    conditions: {study: parametric, vehicle: dump_8dof, road: uer, bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.*
    x_quantity: speed_kmh
    unit: Hz
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F20b.8dof.uer.wheel_domfreq_vs_speed.csv, datasets: [FL, FR, RFL, RFR, RRL, RRR]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.15, reason: "as F19a"}
  - id: F21.bridge_domfreq_vs_speed
    source: {ref: "Fig. 21; Section 5.3", quote: "Fig. 21 Dominant frequency variation of bridges according to vehicle speed ... In Fig. 21, the frequencies 2.34 Hz and 3.89 Hz indicate the first and second fundamental natural frequencies of the medium span bridge"}
    kind: ANAL
    conditions: {study: parametric, vehicle: tno_7dof, road: [scr, uer], bridge: [pc_18m, umeda_steel_40m], speeds_kmh: sweep}
    quantity: domfreq_hz.*
    x_quantity: speed_kmh
    unit: Hz
    x_unit: km/h
    tags: [figure]
    figure_data: {file: F21.bridge_domfreq_vs_speed.csv, datasets: [7SS-E, 7SS-I, 7SM-E, 7SM-I, 7US-E, 7US-I, 7UM-E, 7UM-I]}
    scoring:
      rule: pointwise
      tolerance: {rel: 0.15, reason: "as F19a"}
    notes: "datasets by the paper's girder labels; the horizontal lines at 2.34, 3.89, 4.69 and 6.65 Hz are the bridge frequencies (catalogued in Section 3) and need not be digitised."
