//! Unit strings of the port and parameter tables → FMI 2.0 `<Unit>` definitions with SI base-unit exponents.
//! Notation: factors separated by a space or '.', one optional '/', integer exponents written after the symbol
//! (`kg m2`, `N.m`, `m/s2`, `Nm s/rad`). An unknown symbol is an error naming it, so no variable can reach
//! the XML with an undefined unit.
use crate::fmu::error::FmuError;

/// Exponents of kg, m, s, A, K, mol, cd, rad.
pub type Exponents = [i32; 8];

fn symbol(sym: &str) -> Option<Exponents> {
    Some(match sym {
        "kg" => [1, 0, 0, 0, 0, 0, 0, 0],
        "m" => [0, 1, 0, 0, 0, 0, 0, 0],
        "s" => [0, 0, 1, 0, 0, 0, 0, 0],
        "rad" => [0, 0, 0, 0, 0, 0, 0, 1],
        "N" => [1, 1, -2, 0, 0, 0, 0, 0],
        "Nm" => [1, 2, -2, 0, 0, 0, 0, 0],
        "Ns" => [1, 1, -1, 0, 0, 0, 0, 0],
        "Pa" => [1, -1, -2, 0, 0, 0, 0, 0],
        "Hz" => [0, 0, -1, 0, 0, 0, 0, 0],
        "1" => [0; 8],
        _ => return None,
    })
}

/// What is wrong with one factor of a unit string.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnitProblem {
    #[error("unknown unit symbol '{0}'")]
    UnknownSymbol(String),
    #[error("bad exponent in '{0}'")]
    BadExponent(String),
}

fn factor(tok: &str) -> Result<Exponents, UnitProblem> {
    let split = tok.find(|c: char| c == '-' || c.is_ascii_digit()).filter(|&i| i > 0).unwrap_or(tok.len());
    let (sym, exp) = tok.split_at(split);
    let base = symbol(sym).ok_or_else(|| UnitProblem::UnknownSymbol(sym.to_string()))?;
    let e: i32 = if exp.is_empty() { 1 } else { exp.parse().map_err(|_| UnitProblem::BadExponent(tok.to_string()))? };
    Ok(base.map(|b| b * e))
}

/// Base-unit exponents of a unit string ("" is dimensionless).
pub fn exponents(unit: &str) -> Result<Exponents, FmuError> {
    let mut total = [0; 8];
    let (num, den) = match unit.split_once('/') {
        Some((n, d)) => (n, d),
        None => (unit, ""),
    };
    for (part, sign) in [(num, 1), (den, -1)] {
        for tok in part.split([' ', '.', '*']).filter(|t| !t.is_empty()) {
            let f = factor(tok).map_err(|problem| FmuError::Unit { unit: unit.to_string(), problem })?;
            for k in 0..8 {
                total[k] += sign * f[k];
            }
        }
    }
    Ok(total)
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn compound_units() {
        assert_eq!(exponents("N.m").unwrap(), [1, 2, -2, 0, 0, 0, 0, 0]);
        assert_eq!(exponents("m/s2").unwrap(), [0, 1, -2, 0, 0, 0, 0, 0]);
        assert_eq!(exponents("kg m2").unwrap(), [1, 2, 0, 0, 0, 0, 0, 0]);
        assert_eq!(exponents("Nm s/rad").unwrap(), [1, 2, -1, 0, 0, 0, 0, -1]);
        assert_eq!(exponents("1/m").unwrap(), [0, -1, 0, 0, 0, 0, 0, 0]);
        assert!(exponents("furlong").is_err());
    }
}
