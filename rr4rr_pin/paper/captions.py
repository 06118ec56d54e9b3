"""Captions of the report's figures: what the paper's figure shows, and what is compared.

Keyed by the figure names the studies give (``fig09_tau3_T_stop_0`` ...); a
figure named ``validation_*`` belongs to the report's validation section.
"""

from __future__ import annotations

#: Caption by figure name prefix (the part before the first underscore, or the whole name).
CAPTIONS: dict[str, str] = {
    "fig03": (
        "Fig. 3 of the paper compares the workspaces of the SCARA and the RR-4R-R. Here: the plan view "
        "reachable over the whole stroke and the vertical section, from the robot's joint ranges; their "
        "areas and the volume ratio are entries sec3.* of the table ('slightly smaller')."
    ),
    "fig05": (
        "Fig. 5: free vibration theta3(t) in the vertical plane for the torsional spring (TS), the coil "
        "spring (LS) and the linear model, released at rest from 1, 5 and 20 deg. Here: Pinocchio with "
        "J1, J2, J4 locked and the spring as body forces; the peaks and periods are Table 1 (table1.*)."
    ),
    "fig06": (
        "Fig. 6: the natural period T_n versus the payload mass m_p. Here: Eq. (41) with the spring tuned "
        "at m_p = 0.5 kg; the printed range (-3.5 %, +27.0 %) is compared in fig6.* (see the errata: "
        "+27 % is reached near 5 kg, not at 2 kg)."
    ),
    "fig07": (
        "Fig. 7: the square trajectory S, its path, the external coordinates x, y, z and the joint angles, "
        "T_vert = 1 s. Here: the same law (half-cosine horizontal, full-cosine vertical); not a number "
        "compared, the shape is checked by eye and by tests/test_trajectories.py."
    ),
    "fig08": (
        "Fig. 8: the actuator torques tau1..tau4 on S, T_vert = 1 s, with WB, EB, TS and LS tuned to "
        "T_n = 0.7 s; only tau3 depends on the device. Here: Pinocchio; the peaks are entries fig8.*."
    ),
    "fig09": (
        "Fig. 9: tau3 with EB, TS and LS tuned to T_n = 0.7, 1.0 and 1.6 s, S, T_vert = 1 s, no stops. "
        "Here: the same curves; their peaks are entries fig9.* (the paper prints no number)."
    ),
    "fig10": (
        "Fig. 10: tau3 of TS and LS from the complete Eqs. (24), (28) (solid) and the simplified "
        "Eqs. (33), (37) (dashed), T_n = 0.7 s. Here: the same; the largest gap is entry fig10.*."
    ),
    "fig11": (
        "Fig. 11: as Fig. 9 with stops of 0.2 s at A1..A4: tau3 is not zero during the stops, lower with "
        "LS than with TS. Here: the same curves; peaks in fig11.*."
    ),
    "fig12": (
        "Fig. 12: the elastic moments of TS and LS and the gravity moment versus theta3, for T_n = 0.7, "
        "1.0 and 1.6 s. Here: the devices' closed-form moments (equal to Pinocchio's, tests/test_springs.py)."
    ),
    "fig13": (
        "Fig. 13: the radial trajectory R, C -> B_i -> C in 12 directions, T_vert = 1 s. Here: the same law."
    ),
    "fig14": (
        "Fig. 14: ICE and tau3,max in % of WB over (T_vert, T_n), trajectory S, no stops; the natural "
        "balancing's valley follows T_n = T_vert. Here: the same maps from the sweep (sweep.nc)."
    ),
    "fig15": "Fig. 15: as Fig. 14, trajectory S, stops of 0.2 T_vert. Here: the same maps from the sweep.",
    "fig16": "Fig. 16: as Fig. 14, trajectory R, no stops. Here: the same maps from the sweep.",
    "fig17": "Fig. 17: as Fig. 14, trajectory R, stops of 0.2 T_vert. Here: the same maps from the sweep.",
    "fig18": (
        "Fig. 18: the thresholds of convenience, the T_vert above which TS (or LS) beats EB, for ICE "
        "(left) and tau3,max (right). Here: thresholds found by Brent's method on each map's cells."
    ),
    "fig19": (
        "Fig. 19: TS - EB and LS - EB at resonance (T_n = T_vert), in % of WB, for ICE and tau3,max. "
        "Here: the same sections; the hollow diamonds are the values Section 9 quotes at T_vert = 0.4 s, "
        "on the curve each belongs to (entries fig19.*, status investigated: the section 'Fig. 19 at "
        "the fastest motion' and the errata, Section 9, give where the model meets each)."
    ),
    "fig19_readings": (
        "The readings of Section 9 (rows) on the four values it quotes at T_vert = 0.4 s (panels): "
        "each dot is the value the model gives under that reading, at T_n = T_vert = 0.4 s; the grey "
        "band is the printed value within half its last digit; a larger dot meets it. Colours: the "
        "kind of reading (black this package, green tuning, blue task, purple model, orange index, "
        "red normalization). No row meets all four: table fig19_readings."
    ),
    "fig20a": (
        "Fig. 20a: tau3 on S with a payload of 1 kg on A2A3 and A4A1 only, springs tuned for T_n = 1 s "
        "with 1 kg, T_vert = 0.9670 s (the mean of T_n0 and T_n1) for every move. Compared: fig20a.*."
    ),
    "fig20b": (
        "Fig. 20b: as Fig. 20a with T_vert = T_n0 on the moves without payload and 1 s on those with it. "
        "Compared: fig20b.*."
    ),
    "design": (
        "The design file of this report: its own spring (design) beside WB, EB and the springs tuned "
        "to resonance (T_n = the tasks' weighted mean T_vert) on the same robot, ICE and tau3,max in % of "
        "WB per task and weighted over the mix. Entries design.*; the same numbers as rr4rr simulate "
        "--design FILE --balancing X."
    ),
}

VALIDATION_CAPTIONS: dict[str, str] = {
    "validation_closed_form": (
        "Closed form (Eqs. 24, 29-31, errata applied) against Pinocchio's RNEA projected on the closed "
        "loop, on random states inside the joint ranges: the residual of every actuator torque."
    ),
    "validation_energy_drift": (
        "Energy of the Pinocchio free vibration (LS, 20 deg, 10 periods): the integrator's drift "
        "relative to the peak kinetic energy."
    ),
}


def caption(name: str) -> str:
    """The caption of figure ``name``; the name itself when none is written."""
    if name in VALIDATION_CAPTIONS:
        return VALIDATION_CAPTIONS[name]
    return CAPTIONS.get(name) or CAPTIONS.get(name.split("_")[0]) or name


def is_validation(name: str) -> bool:
    """Whether figure ``name`` belongs to the validation section."""
    return name.startswith("validation")
