"""A closed-form simple beam with the ModalBridge interface, for solver verification.

Independent of vbisim.bridge: mass-normalised sine modes of a simply supported
Euler-Bernoulli beam, phi_n(x) = sqrt(2 / (m L)) sin(n pi x / L),
omega_n = (n pi / L)^2 sqrt(EI / m).
"""

import numpy as np


class SineBeam:
    def __init__(self, span_m, EI_Nm2, mass_per_m_kg, n_modes, damping_ratio=0.0, name="beam"):
        self.name = name
        self.span_m = span_m
        self.EI = EI_Nm2
        self.m = mass_per_m_kg
        self.n = np.arange(1, n_modes + 1)
        self.n_modes = n_modes
        self.kn = self.n * np.pi / span_m
        self.omega_rad_s = self.kn**2 * np.sqrt(EI_Nm2 / mass_per_m_kg)
        self.freq_hz = self.omega_rad_s / (2 * np.pi)
        self.damping_ratio = np.full(n_modes, float(damping_ratio))
        self.scale = np.sqrt(2.0 / (mass_per_m_kg * span_m))
        self.girder_ids = ("mid",)
        self.deck_y_range_m = (-np.inf, np.inf)  # a line beam: no lateral deck edge

    def _inside(self, x):
        x = np.atleast_1d(np.asarray(x, dtype=float))
        return x, ((x >= 0) & (x <= self.span_m)).astype(float)[:, None]

    def modal_load(self, x, y=0.0):
        x, on = self._inside(x)
        return self.scale * np.sin(np.outer(x, self.kn)) * on

    def modal_load_slope(self, x, y=0.0):
        x, on = self._inside(x)
        return self.scale * self.kn * np.cos(np.outer(x, self.kn)) * on

    def girder_midspan_modes(self):
        return self.modal_load([self.span_m / 2])

    def girder_midspan_strain_modes(self):
        return np.zeros((1, self.n_modes))

    def metrics(self):
        return {f"bridge_freq_hz.{i + 1}": float(f) for i, f in enumerate(self.freq_hz)}
