//! The four corners and their naming (docs/architecture.md §3: `FL FR RL RR`).

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Corner {
    FL,
    FR,
    RL,
    RR,
}

impl Corner {
    pub const ALL: [Corner; 4] = [Corner::FL, Corner::FR, Corner::RL, Corner::RR];

    pub fn name(self) -> &'static str {
        match self {
            Corner::FL => "FL",
            Corner::FR => "FR",
            Corner::RL => "RL",
            Corner::RR => "RR",
        }
    }

    /// +1 for a left corner (y > 0), −1 for a right one.
    pub fn side(self) -> f64 {
        match self {
            Corner::FL | Corner::RL => 1.0,
            Corner::FR | Corner::RR => -1.0,
        }
    }

    pub fn is_front(self) -> bool {
        matches!(self, Corner::FL | Corner::FR)
    }

    pub fn index(self) -> usize {
        self as usize
    }

    /// The other corner of the same axle (anti-roll bar partner).
    pub fn partner(self) -> Corner {
        match self {
            Corner::FL => Corner::FR,
            Corner::FR => Corner::FL,
            Corner::RL => Corner::RR,
            Corner::RR => Corner::RL,
        }
    }

    pub fn parse(s: &str) -> Option<Corner> {
        Corner::ALL.into_iter().find(|c| c.name().eq_ignore_ascii_case(s))
    }
}
