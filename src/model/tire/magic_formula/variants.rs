//! The same tyre changed: with a scaled vertical stiffness, at another inflation pressure, mounted on the
//! other side (mirrored), or for a given side.

use super::coefficients::{MagicFormula, MfVersion, Side};

impl MagicFormula {
    /// The same tyre with its vertical stiffness scaled by `scale` (on LCZ, the file's own scaling factor of
    /// the vertical stiffness: the elastic force, the static deflection and the stiffness all follow).
    pub fn with_vertical_stiffness_scaled(&self, scale: f64) -> MagicFormula {
        let mut c = self.c.clone();
        c.LCZ *= scale;
        MagicFormula::build(c, self.version, self.side, self.source.clone(), self.deflection_curve.clone(), self.relax_x, self.relax_y)
    }

    /// The same tyre at another inflation pressure (Pa); the pressure terms need a nominal pressure in
    /// the file (otherwise it is set to `p` and dpi stays 0).
    pub fn with_inflation_pressure(&self, p: f64) -> MagicFormula {
        let mut c = self.c.clone();
        c.p = p;
        if !(c.p0 > 0.0) {
            c.p0 = p;
        }
        MagicFormula::build(c, self.version, self.side, self.source.clone(), self.deflection_curve.clone(), self.relax_x, self.relax_y)
    }

    /// The same tyre mounted on the other side of the vehicle. With the slip state taken in the ISO
    /// axes of that wheel, `m.forces(k, a, g)` is the mirror image of `self.forces(k, -a, -g)`:
    /// Fx, My equal; Fy, Mx, Mz opposite. Flips the sign of the coefficients that make the tyre
    /// asymmetric (the 18 of Chrono's ChPac02Tire): PHY1, PHY2, PVY1, PVY2, PEY3, RHX1, RBY3, RVY1,
    /// RVY2, QBZ4, QDZ3 (MF 5.2 only: MF 6.1 uses |gamma|), QDZ6, QDZ7, QEZ4, QHZ1, QHZ2, SSZ1, QSX1.
    /// Terms multiplying an odd power of alpha or gamma mirror by themselves.
    pub fn mirrored(&self) -> MagicFormula {
        let mut c = self.c.clone();
        for v in [
            &mut c.PHY1,
            &mut c.PHY2,
            &mut c.PVY1,
            &mut c.PVY2,
            &mut c.PEY3,
            &mut c.RHX1,
            &mut c.RBY3,
            &mut c.RVY1,
            &mut c.RVY2,
            &mut c.QBZ4,
            &mut c.QDZ6,
            &mut c.QDZ7,
            &mut c.QEZ4,
            &mut c.QHZ1,
            &mut c.QHZ2,
            &mut c.SSZ1,
        ] {
            *v = -*v;
        }
        c.QSX[1] = -c.QSX[1];
        if self.version == MfVersion::Mf52 {
            c.QDZ3 = -c.QDZ3;
        }
        MagicFormula::build(c, self.version, self.side.other(), self.source.clone(), self.deflection_curve.clone(), self.relax_x, self.relax_y)
    }

    /// The tyre for a wheel on `side`: `self` if it matches TYRESIDE, else [`MagicFormula::mirrored`].
    pub fn for_side(&self, side: Side) -> MagicFormula {
        if side == self.side {
            self.clone()
        } else {
            self.mirrored()
        }
    }
}
