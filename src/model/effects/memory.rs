//! An effect's memory as numbers: what the simulation state and the FMU state hold of it. Every effect declares
//! its memory type (`Effect::Memory`); the catalogue lays the effects' memories side by side in
//! [`super::EffectState`] and flattens them in catalogue order.

/// A fixed-size block of numbers, written and read in one order.
pub trait Memory: Copy + Default + PartialEq + std::fmt::Debug {
    const LEN: usize;
    fn write(&self, out: &mut Vec<f64>);
    /// The inverse of `write`; `s` holds exactly `LEN` numbers.
    fn read(s: &[f64]) -> Self;
}

impl Memory for () {
    const LEN: usize = 0;
    fn write(&self, _: &mut Vec<f64>) {}
    fn read(_: &[f64]) -> Self {}
}

impl Memory for f64 {
    const LEN: usize = 1;
    fn write(&self, out: &mut Vec<f64>) {
        out.push(*self);
    }
    fn read(s: &[f64]) -> Self {
        s[0]
    }
}

impl<T: Memory, const N: usize> Memory for [T; N]
where
    [T; N]: Default,
{
    const LEN: usize = N * T::LEN;
    fn write(&self, out: &mut Vec<f64>) {
        self.iter().for_each(|m| m.write(out));
    }
    fn read(s: &[f64]) -> Self {
        std::array::from_fn(|k| T::read(&s[k * T::LEN..(k + 1) * T::LEN]))
    }
}

impl Memory for crate::model::tire::ring::RingHysteresis {
    const LEN: usize = Self::LEN;
    fn write(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&self.to_array());
    }
    fn read(s: &[f64]) -> Self {
        Self::from_slice(s).expect("RingHysteresis::LEN numbers")
    }
}
