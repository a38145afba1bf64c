#pragma once
// The melting band of SPEC.md section 4 per unit mass: the band kernel W_T of the
// effective-capacity model (paper eq. 14-15), and the enthalpy H(T) of the enthalpy model
// with its inverse. Both share the sensible part: C_s below the band, C_m = (C_s + C_l)/2
// inside, C_l above, continuous, H_sensible = C_s T below the band.
namespace spherule {

struct MeltingCurve {
    double Tm = 0, L = 0, dT = 1;  // melting point, latent heat, half-width of the band
    double Cs = 1, Cl = 1;         // solid and liquid capacities

    double Cm() const { return 0.5 * (Cs + Cl); }
    // W_T(x): the 1D Wendland C2 kernel scaled to [-dT, dT], unit integral.
    double bandKernel(double x) const;
    // The integral of W_T from -dT to T - Tm: the smooth liquid fraction of effectiveCapacity.
    double smoothFraction(double T) const;
    // (T - Tm + dT)/(2 dT) clamped to [0, 1]: the enthalpy model's linear release.
    double linearFraction(double T) const;
    // The sensible part alone (J/kg).
    double sensibleEnthalpy(double T) const;
    // Enthalpy model: H = sensible + L linearFraction, piecewise linear and increasing.
    double enthalpy(double T) const;
    double temperature(double H) const;  // inverse of enthalpy()
    // dH/dT of the enthalpy model at T: C_m + L/(2 dT) inside the band.
    double apparentCapacity(double T) const;
    // C outside the band, C_m inside (the capacity of the sensible part).
    double sensibleCapacity(double T) const;
};

}  // namespace spherule
