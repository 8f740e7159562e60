//! Checks of an ASCII OpenCRG file that its reader lets through, as OpenCRG's C API does: a data field that is
//! not a number is read as a missing value and then filled, a data section of missing values only makes a flat
//! road, and fewer cross sections than the header's reference line asks for make a shorter road. Each would
//! give a road other than the file's without a word; here each is an error with its line.

/// Width of one value in an ASCII data record (OpenCRG's `KD` format).
const FIELD: usize = 10;

/// Checks `text`, an OpenCRG file whose grid the reader found `nu` cross sections long (binary data sections
/// are not checked).
pub fn check(text: &str, nu: usize) -> Result<(), String> {
    let lines: Vec<&str> = text.lines().collect();
    let Some(start) = lines.iter().position(|l| l.starts_with("$$$$")) else { return Ok(()) };
    let (mut values, mut missing) = (0usize, 0usize);
    for (k, line) in lines.iter().enumerate().skip(start + 1) {
        if line.starts_with('$') {
            break;
        }
        let line = line.trim_end();
        if !line.is_ascii() {
            return Ok(());
        }
        for (f, field) in line.as_bytes().chunks(FIELD).enumerate() {
            let field = std::str::from_utf8(field).expect("ASCII").trim();
            match field {
                "" => {}
                "*missing*" => missing += 1,
                "**unused**" => {}
                v if v.bytes().all(|c| b"0123456789+-.eEdD".contains(&c)) && v.replace(['d', 'D'], "e").parse::<f64>().is_ok() => values += 1,
                v => return Err(format!("line {}, value {}: `{v}` is not a number (nor *missing*)", k + 1, f + 1)),
            }
        }
    }
    if values == 0 && missing > 0 {
        return Err(format!("every one of the {missing} values of the data section (from line {}) is *missing*", start + 2));
    }
    if let Some(expected) = cross_sections(&lines) {
        if expected != nu {
            return Err(format!(
                "the data section holds {nu} cross sections, the header's reference line (REFERENCE_LINE_START_U .. END_U by \
                 INCREMENT) needs {expected}"
            ));
        }
    }
    Ok(())
}

/// The number of cross sections the `$ROAD_CRG` header's reference line asks for, when it gives its end.
fn cross_sections(lines: &[&str]) -> Option<usize> {
    let value = |key: &str| {
        lines.iter().find_map(|l| {
            let (k, v) = l.split_once('=')?;
            let v = v.split('!').next()?.trim();
            k.trim().eq_ignore_ascii_case(key).then(|| v.parse::<f64>().ok()).flatten()
        })
    };
    let end = value("REFERENCE_LINE_END_U")?;
    let start = value("REFERENCE_LINE_START_U").unwrap_or(0.0);
    let inc = value("REFERENCE_LINE_INCREMENT").unwrap_or(0.01);
    (inc > 0.0 && end > start).then(|| ((end - start) / inc).round() as usize + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "$ROAD_CRG\nREFERENCE_LINE_START_U = 0.0\nREFERENCE_LINE_END_U = 2.0\nREFERENCE_LINE_INCREMENT = 1.0\n$\n";
    const SEP: &str = "$$$$$$$$10$$$$$$$$20\n";

    #[test]
    fn text_a_missing_section_and_a_short_grid_are_named() {
        let good = format!("{HEADER}{SEP} 0.0000000 0.0100000\n 0.0100000 0.0000000\n 0.0000000 *missing*\n");
        assert_eq!(check(&good, 3), Ok(()));
        let text = good.replace(" 0.0100000 0.0000000", " abc       0.0000000");
        assert!(check(&text, 3).unwrap_err().contains("line 8, value 1: `abc`"));
        let all_missing = format!("{HEADER}{SEP}{}", " *missing* *missing*\n".repeat(3));
        assert!(check(&all_missing, 3).unwrap_err().contains("every one of the 6 values"));
        assert!(check(&good, 2).unwrap_err().contains("holds 2 cross sections") && check(&good, 2).unwrap_err().contains("needs 3"));
    }
}
