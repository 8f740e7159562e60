//! A fixed-step co-simulation master for split vehicles: members are connected by port name
//! (`subsystem::connections`); at every communication point the output → input exchange is repeated
//! `exchanges` times (the members have direct feedthrough, so the algebraic chain body → corner → tyre →
//! corner → body settles), then every member steps with its inputs held (Jacobi). Generic over what a member
//! is: an in-process subsystem here, an imported FMU in the tests.

use super::error::MemberFailed;
use super::{connections, Connection, SubsystemError, Unwired};

/// One member of a co-simulation.
pub trait Member {
    /// What a member's calls can fail with (the master names the member around it).
    type Error: std::error::Error + 'static;
    fn name(&self) -> &str;
    fn input_names(&self) -> Vec<String>;
    fn output_names(&self) -> Vec<String>;
    fn set_inputs(&mut self, values: &[f64]) -> Result<(), Self::Error>;
    fn outputs(&mut self) -> Result<Vec<f64>, Self::Error>;
    fn step(&mut self, t: f64, h: f64) -> Result<(), Self::Error>;
}

/// The member's error named by the member.
fn named<M: Member>(m: &M) -> impl FnOnce(M::Error) -> MemberFailed<M::Error> + '_ {
    move |source| MemberFailed { member: m.name().to_string(), source }
}

/// Where one input of one member comes from.
#[derive(Debug, Clone, Copy)]
enum Source {
    Output { member: usize, index: usize },
    System(usize),
}

pub struct Master<M: Member> {
    pub members: Vec<M>,
    sources: Vec<Vec<Source>>,
    /// System inputs (`driver.*`, `road.*`) by name.
    pub system_inputs: Vec<String>,
    outputs: Vec<Vec<f64>>,
    pub exchanges: usize,
    pub t: f64,
    initialised: bool,
}

impl<M: Member> Master<M> {
    pub fn new(members: Vec<M>, exchanges: usize) -> Result<Self, Unwired> {
        let table: Vec<(String, Vec<String>, Vec<String>)> = members.iter().map(|m| (m.name().to_string(), m.input_names(), m.output_names())).collect();
        let conns: Vec<Connection> = connections(&table)?;
        let mut system_inputs: Vec<String> = Vec::new();
        let mut sources = Vec::new();
        for (inst, inputs, _) in &table {
            let mut src = Vec::new();
            for name in inputs {
                let ((from, out), _) =
                    conns.iter().find(|(_, (to, inp))| to == inst && inp == name).ok_or_else(|| Unwired { instance: inst.clone(), input: name.clone() })?;
                src.push(match from {
                    Some(f) => {
                        let member = table.iter().position(|(n, _, _)| n == f).expect("source member");
                        Source::Output { member, index: table[member].2.iter().position(|o| o == out).expect("source output") }
                    }
                    None => {
                        if !system_inputs.contains(out) {
                            system_inputs.push(out.clone());
                        }
                        Source::System(system_inputs.iter().position(|s| s == out).unwrap())
                    }
                });
            }
            sources.push(src);
        }
        let outputs = vec![Vec::new(); members.len()];
        Ok(Self { members, sources, system_inputs, outputs, exchanges, t: 0.0, initialised: false })
    }

    /// Output → input exchange at the current communication point, with the system inputs `system`. The first
    /// exchange (initialisation: inputs still at their start values) runs three times as many passes.
    pub fn exchange(&mut self, system: &[f64]) -> Result<(), MemberFailed<M::Error>> {
        let passes = if self.initialised { self.exchanges.max(1) } else { 3 * self.exchanges.max(1) };
        self.initialised = true;
        for _ in 0..passes {
            for (k, m) in self.members.iter_mut().enumerate() {
                self.outputs[k] = m.outputs().map_err(named(m))?;
            }
            for (k, m) in self.members.iter_mut().enumerate() {
                let values: Vec<f64> = self.sources[k]
                    .iter()
                    .map(|s| match *s {
                        Source::Output { member, index } => self.outputs[member][index],
                        Source::System(i) => system[i],
                    })
                    .collect();
                m.set_inputs(&values).map_err(named(m))?;
            }
        }
        for (k, m) in self.members.iter_mut().enumerate() {
            self.outputs[k] = m.outputs().map_err(named(m))?;
        }
        Ok(())
    }

    /// One communication step of `h` (call `exchange` first).
    pub fn step(&mut self, h: f64) -> Result<(), MemberFailed<M::Error>> {
        for m in self.members.iter_mut() {
            m.step(self.t, h).map_err(named(m))?;
        }
        self.t += h;
        Ok(())
    }

    /// The latest value of output `name` of any member (as exchanged).
    pub fn output(&self, name: &str) -> Option<f64> {
        for (k, m) in self.members.iter().enumerate() {
            if let Some(i) = m.output_names().iter().position(|o| o == name) {
                return self.outputs[k].get(i).copied();
            }
        }
        None
    }

    /// Index (member, output) of a name, for fast repeated reads.
    pub fn locate(&self, name: &str) -> Option<(usize, usize)> {
        self.members.iter().enumerate().find_map(|(k, m)| m.output_names().iter().position(|o| o == name).map(|i| (k, i)))
    }

    pub fn value(&self, at: (usize, usize)) -> f64 {
        self.outputs[at.0][at.1]
    }
}

/// An in-process subsystem as a member.
pub struct LocalMember {
    pub name: String,
    pub sim: super::runner::SubsystemSim,
    outputs: Vec<String>,
}

impl LocalMember {
    pub fn new(sim: super::runner::SubsystemSim) -> Self {
        let name = sim.sub.kind().instance(sim.sub.corner());
        let outputs = sim.sub.output_ports().into_iter().map(|p| p.name).collect();
        Self { name, sim, outputs }
    }
}

impl Member for LocalMember {
    type Error = SubsystemError;
    fn name(&self) -> &str {
        &self.name
    }
    fn input_names(&self) -> Vec<String> {
        self.sim.sub.inputs().iter().map(|p| p.name.clone()).collect()
    }
    fn output_names(&self) -> Vec<String> {
        self.outputs.clone()
    }
    fn set_inputs(&mut self, values: &[f64]) -> Result<(), SubsystemError> {
        self.sim.u.copy_from_slice(values);
        Ok(())
    }
    fn outputs(&mut self) -> Result<Vec<f64>, SubsystemError> {
        let mut v = Vec::new();
        self.sim.outputs(&mut v);
        Ok(v)
    }
    fn step(&mut self, _t: f64, h: f64) -> Result<(), SubsystemError> {
        self.sim.step(h)
    }
}
