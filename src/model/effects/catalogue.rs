//! The catalogue macro: from one line per effect (`name: Type`) it derives the vehicle file's `[effects]`
//! table ([`EffectsParams`](super::EffectsParams)), the effects' memory ([`EffectState`](super::EffectState))
//! and what they precompute ([`BuiltEffects`](super::BuiltEffects)), the dispatch of every site's terms in
//! catalogue order, access by name and the list of descriptors. The list itself is in `effects/mod.rs`.

/// See the module doc. `name: Type` declares the module `name` (the effect's file `effects/name.rs`) whose
/// `Type` implements `Effect`; `name` is its descriptor's name and its key under `effects.` (a unit test checks
/// that they agree).
#[macro_export]
macro_rules! effect_catalogue {
    ($( $name:ident : $ty:ident ),* $(,)?) => {
        $( pub mod $name; )*
        $( pub use $name::$ty; )*

        /// The effect catalogue's parameters: one group per effect, `[effects.<name>]` in vehicle files.
        #[derive(Debug, Clone, Default, PartialEq)]
        pub struct EffectsParams {
            $( pub $name: $ty, )*
        }

        impl $crate::params::Params for EffectsParams {
            fn visit(&mut self, v: &mut dyn $crate::params::Visitor) {
                $(
                    v.enter(stringify!($name), <$ty as Effect>::DESCRIPTOR.group_doc);
                    $crate::params::Params::visit(&mut self.$name, v);
                    v.leave();
                )*
            }
            fn check(&self) -> Result<(), $crate::params::RelationError> {
                $( Effect::validate(&self.$name).map_err(|e| e.within(stringify!($name)))?; )*
                Ok(())
            }
        }

        /// The memory of the effects (part of the simulation and FMU state), updated once per integration step:
        /// each effect's `Memory`, flattened in catalogue order.
        #[derive(Debug, Clone, Copy, Default, PartialEq)]
        pub struct EffectState {
            $( pub $name: <$ty as Effect>::Memory, )*
        }

        impl EffectState {
            pub const LEN: usize = 0 $( + <<$ty as Effect>::Memory as Memory>::LEN )*;

            pub fn to_vec(&self) -> Vec<f64> {
                let mut v = Vec::with_capacity(Self::LEN);
                $( Memory::write(&self.$name, &mut v); )*
                v
            }

            /// The inverse of `to_vec` (None for a slice of another length).
            pub fn from_slice(s: &[f64]) -> Option<Self> {
                if s.len() != Self::LEN {
                    return None;
                }
                let mut at = 0;
                Some(Self {
                    $( $name: {
                        let n = <<$ty as Effect>::Memory as Memory>::LEN;
                        at += n;
                        Memory::read(&s[at - n..at])
                    }, )*
                })
            }
        }

        /// What the effects precompute from their parameters when the vehicle is built.
        #[derive(Debug, Clone)]
        pub struct BuiltEffects {
            $( pub $name: <$ty as Effect>::Built, )*
        }

        /// Every effect's descriptor, in catalogue order.
        pub const CATALOGUE: &[Descriptor] = &[ $( <$ty as Effect>::DESCRIPTOR, )* ];

        impl EffectsParams {
            pub fn build(&self, ctx: &BuildContext) -> Result<BuiltEffects, $crate::params::RelationError> {
                Ok(BuiltEffects { $( $name: self.$name.build(ctx)?, )* })
            }

            /// Sum of the additive suspension forces at the wheel of the effects that are on.
            pub fn wheel_force(&self, built: &BuiltEffects, st: &EffectState, m: &CornerMotion) -> f64 {
                let mut f = 0.0;
                $(
                    let a = self.$name.active();
                    if a != 0.0 {
                        if let Some(x) = self.$name.wheel_force(a, &built.$name, &st.$name, m) {
                            f += x;
                        }
                    }
                )*
                f
            }

            /// The damper path's force at the wheel from the first effect that is on and replaces the damper's
            /// own F–v; None: the damper's table acts alone.
            pub fn damper_force(&self, st: &EffectState, m: &CornerMotion) -> Option<f64> {
                $(
                    let a = self.$name.active();
                    if a != 0.0 {
                        if let Some(x) = self.$name.damper_force(a, &st.$name, m) {
                            return Some(x);
                        }
                    }
                )*
                None
            }

            /// The corner effects' memory after a step that ended at `m`.
            pub fn after_corner_step(&self, st: &mut EffectState, m: &CornerMotion) {
                $(
                    let a = self.$name.active();
                    if a != 0.0 {
                        self.$name.after_corner_step(a, &mut st.$name, m);
                    }
                )*
            }

            /// Sum of the additive forces at the rack of the effects that are on.
            pub fn rack_force(&self, st: &EffectState, m: &RackMotion) -> f64 {
                let mut f = 0.0;
                $(
                    let a = self.$name.active();
                    if a != 0.0 {
                        if let Some(x) = self.$name.rack_force(a, &st.$name, m) {
                            f += x;
                        }
                    }
                )*
                f
            }

            /// The steering effects' memory after a step that ended at `m`.
            pub fn after_steering_step(&self, st: &mut EffectState, m: &RackMotion) {
                $(
                    let a = self.$name.active();
                    if a != 0.0 {
                        self.$name.after_steering_step(a, &mut st.$name, m);
                    }
                )*
            }

            /// Switch and amplitude of the effect of that name.
            pub fn switch_of(&self, name: &str) -> Option<Switch> {
                $( if name == stringify!($name) { return Some(self.$name.switch()); } )*
                None
            }

            /// The switch and amplitude of the effect of that name, to change them (bounds unchecked: the
            /// parameter table's setters check them).
            pub fn switch_mut(&mut self, name: &str) -> Option<(&mut bool, &mut f64)> {
                $( if name == stringify!($name) { return Some(self.$name.switch_mut()); } )*
                None
            }

            /// The amplitude of the named effect when it is on, else 0; None for an unknown name.
            pub fn active(&self, name: &str) -> Option<f64> {
                self.switch_of(name).map(|s| if s.enabled { s.amplitude } else { 0.0 })
            }

            /// The field names, in catalogue order (for the test that they are the descriptors' names).
            #[doc(hidden)]
            pub const FIELD_NAMES: &[&str] = &[ $( stringify!($name), )* ];
        }
    };
}
