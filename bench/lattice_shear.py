#!/usr/bin/python3
"""Shear stiffness of an SPH particle lattice under pressure, and what it does to a viscous RT mode.

A uniform simple shear x -> x + γ y of a lattice keeps every volume, but its kernel sum S(γ) = ΔV Σ_j W(x_j)
changes: S(γ) = S(0) (1 + ½ s γ² + …). The continuity schemes (③ ④) integrate Dρ/Dt with the SPH divergence,
whose time integral is ln S, so a sheared arrangement is compressed by δS/S and stores the energy
P δS/S per unit volume: an elastic shear modulus

    G = P s,   s = S''(0)/S(0)   (zero in the continuum; docs/rti.md, "The restoring force").

Kelvin–Voigt half-spaces (Δρ g against the viscous stress 2kη and the elastic 2kG of both layers, the
lattice unstrained at the start) give for the interface amplitude ζ with the seed ζ0

    2k Ση dζ/dt = Δρ g ζ − 2k ΣG (ζ − ζ0):

growth at σ = (Δρg/2k − ΣG)/Ση if ΣG < Δρg/2k, otherwise saturation at ζ_eq = ζ0 ΣG / (ΣG − Δρg/2k).

Prints s for the triangular ("hexagonal") lattice of the engine (rows of spacing a, h = h_factor Δx with
Δx = a (√3/2)^½ the spacing of equal area) for Wendland C2, C4 and the cubic spline, and the prediction
for the two RT scenes (bench/rt-scenes/viscous-rt-tait-2d.json, schemas/examples/rti-iron-silicate-2d.json).
Usage: /usr/bin/python3 bench/lattice_shear.py
"""

import math

import numpy as np

KERNELS = {  # 2-D normalisation C and shape f(q), q = r/(2h), W = C f(q) / (2h)²
    "wendland-c2": (7 / math.pi, lambda q: (1 - q) ** 4 * (1 + 4 * q)),
    "wendland-c4": (9 / math.pi, lambda q: (1 - q) ** 6 * (1 + 6 * q + 35 / 3 * q * q)),
    "cubic-spline": (80 / (7 * math.pi), lambda q: np.where(q < 0.5, 0.5 - 3 * q * q + 3 * q ** 3, (1 - q) ** 3)),
}
TRIANGULAR_AREA = math.sqrt(3) / 2  # area per particle over a²


def lattice(n=14):
    i, j = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1))
    return np.stack([(i + 0.5 * (j % 2)).ravel(), (j * math.sqrt(3) / 2).ravel()], 1)


def kernel_sum(points, h_over_a, kernel):
    norm, f = KERNELS[kernel]
    H = 2 * h_over_a
    q = np.hypot(points[:, 0], points[:, 1]) / H
    inside = q < 1
    return TRIANGULAR_AREA * norm * np.sum(f(q[inside])) / H ** 2


def shear_stiffness(h_factor, kernel, d=1e-3):
    """(S(0) − 1, s = S''(0)/S(0)) for a simple shear of the triangular lattice."""
    h_over_a = h_factor * math.sqrt(TRIANGULAR_AREA)
    x = lattice()
    s = [kernel_sum(x @ np.array([[1, g], [0, 1]]).T, h_over_a, kernel) for g in (-d, 0.0, d)]
    return s[1] - 1, (s[0] + s[2] - 2 * s[1]) / (d * d * s[1])


def prediction(s, P, drho, g, k, eta_sum):
    """(σ, ζ_eq/ζ0) of the Kelvin–Voigt model with G = P s in both layers (σ = None when it saturates)."""
    drive, elastic = drho * g / (2 * k), 2 * P * s
    if elastic < drive:
        return (drive - elastic) / eta_sum, None
    return None, elastic / (elastic - drive)


SCENES = {  # P at the interface [Pa], Δρ [kg/m³], g [m/s²], k [1/m], η1 + η2 [Pa s], exact viscous σ [1/s]
    "viscous-rt-tait-2d": (30.0, 1.0, 10.0, 2 * math.pi, 3.0, 0.264),
    "rti-iron-silicate-2d": (6.6e9, 3730.0, 10.0, 2 * math.pi / 2e5, 2e11, 0.00270),
}


def main():
    print("| kernel | h_factor | h/a | S − 1 | s = S''/S | Tait scene | iron–silicate scene |")
    print("|---|---|---|---|---|---|---|")
    for kernel in KERNELS:
        for hf in (1.2, 1.3, 1.4, 1.5, 1.6, 1.8, 2.0):
            s_minus_1, s = shear_stiffness(hf, kernel)
            cells = []
            for P, drho, g, k, eta, exact in SCENES.values():
                sigma, sat = prediction(s, P, drho, g, k, eta)
                creeping = drho * g / (2 * k * eta)  # σ without G, to scale the prediction to the exact rate
                cells.append("saturates at ×%.3g" % sat if sigma is None else "σ = %.3g /s" % (sigma / creeping * exact))
            print("| %s | %.1f | %.3f | %+.2e | %+.4f | %s | %s |" % (
                kernel, hf, hf * math.sqrt(TRIANGULAR_AREA), s_minus_1, s, *cells))


if __name__ == "__main__":
    main()
