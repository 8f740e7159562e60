//! Parameter tables: each parameter is declared once, next to the component that owns it, with key, unit,
//! physical bounds, default and a one-line description (the `params!` macro). One visitor walks the tree for
//! every use: reading and writing vehicle files, printing the documented defaults, validating bounds, and
//! (later) exposing every parameter as an FMU variable. Nothing else lists parameter names, so they cannot drift.

use crate::model::table::TableError;
use std::fmt::Write as _;

/// What can be wrong with a parameter or a parameter file; each names the dotted key.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    #[error("{key} = {value} is outside its physical range [{min}, {max}] {unit}")]
    OutOfRange { key: String, value: f64, min: f64, max: f64, unit: &'static str },
    #[error("{key} is a switch: 0 or 1, not {value}")]
    NotASwitch { key: String, value: f64 },
    #[error("unknown parameter '{0}' (`wheelload params` lists them all)")]
    Unknown(String),
    #[error("unknown text parameter '{0}'")]
    UnknownText(String),
    /// A key in a file that no parameter has.
    #[error("unknown key '{0}'")]
    UnknownKey(String),
    #[error("{key}: expected {expected}, found {found}")]
    WrongType { key: String, expected: String, found: &'static str },
    /// A relation between parameters that single bounds cannot express (`Params::check`).
    #[error("{0}")]
    Relation(RelationError),
    /// Everything wrong in one file, in tree order.
    #[error("{}", .0.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; "))]
    Several(Vec<ParamError>),
}

/// A relation between parameters that single bounds cannot express; names the keys, relative to the group that
/// checked them until [`RelationError::within`] prefixes the group's key.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RelationError {
    /// One parameter must stay below (or not above) another: `must_be` is "below" or "at most".
    #[error("{key} = {value}{} must be {must_be} {limit_key} = {limit}{}", with_space(unit), with_space(unit))]
    Order { key: String, value: f64, must_be: &'static str, limit_key: String, limit: f64, unit: &'static str },
    /// A pair of lists that must make a table.
    #[error("{key}: {error}")]
    Table { key: String, error: TableError },
    /// A table whose ordinates must not fall.
    #[error("{key} must not fall as {along} rises")]
    Falls { key: String, along: String },
    /// A value outside the few its parameter allows.
    #[error("{key} = {value}: must be {allowed}")]
    NotAllowed { key: String, value: f64, allowed: &'static str },
    /// A rule between parameters, in words.
    #[error("{key}: {rule}")]
    Rule { key: String, rule: String },
}

/// " kg" for "kg", nothing for no unit.
fn with_space(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

impl RelationError {
    /// The same error with its keys prefixed by the group's key (`spring.rate` within `axle.front`).
    pub fn within(self, group: &str) -> Self {
        let at = |key: String| format!("{group}.{key}");
        match self {
            RelationError::Order { key, value, must_be, limit_key, limit, unit } => {
                RelationError::Order { key: at(key), value, must_be, limit_key: at(limit_key), limit, unit }
            }
            RelationError::Table { key, error } => RelationError::Table { key: at(key), error },
            RelationError::Falls { key, along } => RelationError::Falls { key: at(key), along: at(along) },
            RelationError::NotAllowed { key, value, allowed } => RelationError::NotAllowed { key: at(key), value, allowed },
            RelationError::Rule { key, rule } => RelationError::Rule { key: at(key), rule },
        }
    }

    /// A table built from the lists `key` and its ordinates, its error named by `key`.
    pub fn table(key: &str) -> impl FnOnce(TableError) -> Self + '_ {
        move |error| RelationError::Table { key: key.to_string(), error }
    }
}

fn out_of_range(key: &str, value: f64, meta: &Meta) -> ParamError {
    ParamError::OutOfRange { key: key.to_string(), value, min: meta.min, max: meta.max, unit: meta.unit }
}

/// What is known about a parameter besides its value.
#[derive(Debug, Clone, Copy)]
pub struct Meta {
    pub unit: &'static str,
    /// Inclusive physical bounds; a value outside is rejected when a file is read.
    pub min: f64,
    pub max: f64,
    pub doc: &'static str,
}

/// Walks a parameter tree. Groups nest with `enter`/`leave`; leaves are reals, tables, flags and texts.
pub trait Visitor {
    fn enter(&mut self, key: &str, doc: &str);
    fn leave(&mut self);
    fn real(&mut self, key: &str, value: &mut f64, meta: &Meta);
    /// A list of reals (curve ordinates or abscissae), each element within the bounds.
    fn table(&mut self, key: &str, value: &mut Vec<f64>, meta: &Meta);
    fn flag(&mut self, key: &str, value: &mut bool, meta: &Meta);
    fn text(&mut self, key: &str, value: &mut String, meta: &Meta);
}

/// A parameter group (a component's parameters, or a whole vehicle).
pub trait Params {
    fn visit(&mut self, v: &mut dyn Visitor);
    /// Checks relations between parameters that single bounds cannot express (e.g. a table's abscissae rising);
    /// its keys are relative to this group (it becomes a [`ParamError::Relation`]).
    fn check(&self) -> Result<(), RelationError> {
        Ok(())
    }
}

/// Declares a parameter struct with its `Default` and its `Params::visit`.
///
/// ```ignore
/// params! {
///     /// Coil spring.
///     pub struct Spring {
///         rate: f64 = 3.0e4 => real("N/m", 1.0, 1e7, "spring rate at the spring"),
///         curve: Vec<f64> = vec![] => table("m", -1.0, 1.0, "abscissae"),
///         sub: Other = Other::default() => group("a nested group"),
///     }
///     check(|s: &Self| s.validate())   // optional: relations between parameters
/// }
/// ```
#[macro_export]
macro_rules! params {
    (
        $(#[$smeta:meta])*
        pub struct $name:ident {
            $(
                $(#[$fmeta:meta])*
                $field:ident : $ty:ty = $default:expr => $kind:ident ( $($arg:expr),* )
            ),* $(,)?
        }
        $(check($chk:expr))?
    ) => {
        $(#[$smeta])*
        #[derive(Debug, Clone, PartialEq)]
        pub struct $name {
            $( $(#[$fmeta])* pub $field: $ty, )*
        }
        impl Default for $name {
            fn default() -> Self {
                Self { $( $field: $default, )* }
            }
        }
        impl $crate::params::Params for $name {
            fn visit(&mut self, v: &mut dyn $crate::params::Visitor) {
                $( $crate::params!(@visit v, stringify!($field), &mut self.$field, $kind ( $($arg),* )); )*
            }
            #[allow(unreachable_code)]
            fn check(&self) -> Result<(), $crate::params::RelationError> {
                $( return ($chk)(self); )?
                Ok(())
            }
        }
    };
    (@visit $v:ident, $key:expr, $val:expr, group ( $doc:expr )) => {{
        $v.enter($key, $doc);
        $crate::params::Params::visit($val, $v);
        $v.leave();
    }};
    (@visit $v:ident, $key:expr, $val:expr, $kind:ident ( $unit:expr, $min:expr, $max:expr, $doc:expr )) => {
        $v.$kind($key, $val, &$crate::params::Meta { unit: $unit, min: $min, max: $max, doc: $doc })
    };
}

/// Dotted key of the current position in the tree, e.g. `axle.front.spring.rate`.
#[derive(Default)]
struct Path(Vec<String>);

impl Path {
    fn key(&self, leaf: &str) -> String {
        let mut s = self.0.join(".");
        if !s.is_empty() {
            s.push('.');
        }
        s.push_str(leaf);
        s
    }
}

/// One flattened real-valued parameter: what the FMU and `--set` address.
#[derive(Debug, Clone)]
pub struct FlatParam {
    pub key: String,
    pub value: f64,
    pub meta: Meta,
}

/// The flattened parameter `key` of `p` (None when it has none of that name).
pub fn find_flat<P: Params + Clone>(p: &P, key: &str) -> Option<FlatParam> {
    flatten(&mut p.clone()).into_iter().find(|f| f.key == key)
}

/// Every real and flag (as 0/1) and every table element (`key[i]`, 1-based as FMI arrays are), in tree order.
pub fn flatten(p: &mut dyn Params) -> Vec<FlatParam> {
    struct F {
        path: Path,
        out: Vec<FlatParam>,
    }
    impl Visitor for F {
        fn enter(&mut self, key: &str, _: &str) {
            self.path.0.push(key.to_string());
        }
        fn leave(&mut self) {
            self.path.0.pop();
        }
        fn real(&mut self, key: &str, value: &mut f64, meta: &Meta) {
            self.out.push(FlatParam { key: self.path.key(key), value: *value, meta: *meta });
        }
        fn table(&mut self, key: &str, value: &mut Vec<f64>, meta: &Meta) {
            for (i, x) in value.iter().enumerate() {
                self.out.push(FlatParam { key: format!("{}[{}]", self.path.key(key), i + 1), value: *x, meta: *meta });
            }
        }
        fn flag(&mut self, key: &str, value: &mut bool, meta: &Meta) {
            let m = Meta { min: 0.0, max: 1.0, ..*meta };
            self.out.push(FlatParam { key: self.path.key(key), value: if *value { 1.0 } else { 0.0 }, meta: m });
        }
        fn text(&mut self, _: &str, _: &mut String, _: &Meta) {}
    }
    let mut f = F { path: Path::default(), out: Vec::new() };
    p.visit(&mut f);
    f.out
}

/// Sets one flattened parameter (`key` or `key[i]`) from a number; the error names the key and the bounds.
pub fn set_flat(p: &mut dyn Params, key: &str, value: f64) -> Result<(), ParamError> {
    let before = assign_flat(p, key, value)?;
    // A refused value leaves the tree as it was.
    p.check().map_err(ParamError::Relation).inspect_err(|_| {
        let _ = assign_flat(p, key, before);
    })
}

/// Sets one flattened parameter within its bounds, without the relations between parameters (`Params::check`),
/// so that several may be set before they are checked together; returns the value it had.
pub fn assign_flat(p: &mut dyn Params, key: &str, value: f64) -> Result<f64, ParamError> {
    struct S<'a> {
        path: Path,
        key: &'a str,
        value: f64,
        found: bool,
        err: Option<ParamError>,
        /// The value the parameter had, to restore when a relation refuses the new one.
        before: f64,
    }
    impl S<'_> {
        fn check(&mut self, k: &str, meta: &Meta) -> bool {
            if !self.value.is_finite() || self.value < meta.min || self.value > meta.max {
                self.err = Some(out_of_range(k, self.value, meta));
                return false;
            }
            true
        }
    }
    impl Visitor for S<'_> {
        fn enter(&mut self, key: &str, _: &str) {
            self.path.0.push(key.to_string());
        }
        fn leave(&mut self) {
            self.path.0.pop();
        }
        fn real(&mut self, key: &str, value: &mut f64, meta: &Meta) {
            let k = self.path.key(key);
            if k == self.key {
                self.found = true;
                if self.check(&k, meta) {
                    self.before = *value;
                    *value = self.value;
                }
            }
        }
        fn table(&mut self, key: &str, value: &mut Vec<f64>, meta: &Meta) {
            let k = self.path.key(key);
            if let Some(rest) = self.key.strip_prefix(k.as_str()) {
                if let Some(idx) = rest.strip_prefix('[').and_then(|r| r.strip_suffix(']')) {
                    if let Ok(i) = idx.parse::<usize>() {
                        if i >= 1 && i <= value.len() {
                            self.found = true;
                            if self.check(self.key, meta) {
                                self.before = value[i - 1];
                                value[i - 1] = self.value;
                            }
                        }
                    }
                }
            }
        }
        fn flag(&mut self, key: &str, value: &mut bool, _: &Meta) {
            if self.path.key(key) == self.key {
                self.found = true;
                if self.value == 0.0 || self.value == 1.0 {
                    self.before = if *value { 1.0 } else { 0.0 };
                    *value = self.value == 1.0;
                } else {
                    self.err = Some(ParamError::NotASwitch { key: self.key.to_string(), value: self.value });
                }
            }
        }
        fn text(&mut self, _: &str, _: &mut String, _: &Meta) {}
    }
    let mut s = S { path: Path::default(), key, value, found: false, err: None, before: f64::NAN };
    p.visit(&mut s);
    if let Some(e) = s.err {
        return Err(e);
    }
    if !s.found {
        return Err(ParamError::Unknown(key.to_string()));
    }
    Ok(s.before)
}

/// Sets a text parameter by key.
pub fn set_text(p: &mut dyn Params, key: &str, value: &str) -> Result<(), ParamError> {
    struct S<'a> {
        path: Path,
        key: &'a str,
        value: &'a str,
        found: bool,
    }
    impl Visitor for S<'_> {
        fn enter(&mut self, key: &str, _: &str) {
            self.path.0.push(key.to_string());
        }
        fn leave(&mut self) {
            self.path.0.pop();
        }
        fn real(&mut self, _: &str, _: &mut f64, _: &Meta) {}
        fn table(&mut self, _: &str, _: &mut Vec<f64>, _: &Meta) {}
        fn flag(&mut self, _: &str, _: &mut bool, _: &Meta) {}
        fn text(&mut self, key: &str, value: &mut String, _: &Meta) {
            if self.path.key(key) == self.key {
                self.found = true;
                *value = self.value.to_string();
            }
        }
    }
    let mut s = S { path: Path::default(), key, value, found: false };
    p.visit(&mut s);
    if s.found {
        Ok(())
    } else {
        Err(ParamError::UnknownText(key.to_string()))
    }
}

/// Reads a parameter tree from a TOML table. Every key must be known and every value within bounds; keys
/// absent from the file keep their defaults (so a vehicle file may hold only what differs from the default).
/// Errors name the dotted key.
pub fn from_toml(p: &mut dyn Params, table: &toml::Table) -> Result<(), ParamError> {
    struct R<'a> {
        path: Path,
        stack: Vec<Option<&'a toml::Table>>,
        seen: Vec<Vec<String>>,
        errors: Vec<ParamError>,
    }
    impl<'a> R<'a> {
        fn current(&self) -> Option<&'a toml::Table> {
            *self.stack.last().unwrap()
        }
        fn get(&mut self, key: &str) -> Option<&'a toml::Value> {
            let t = self.current()?;
            let v = t.get(key)?;
            self.seen.last_mut().unwrap().push(key.to_string());
            Some(v)
        }
        fn number(&mut self, k: &str, v: &toml::Value, meta: &Meta) -> Option<f64> {
            let x = match v {
                toml::Value::Float(f) => *f,
                toml::Value::Integer(i) => *i as f64,
                other => {
                    self.errors.push(ParamError::WrongType { key: k.to_string(), expected: format!("a number in {}", meta.unit), found: other.type_str() });
                    return None;
                }
            };
            if !x.is_finite() || x < meta.min || x > meta.max {
                self.errors.push(out_of_range(k, x, meta));
                return None;
            }
            Some(x)
        }
    }
    impl<'a> Visitor for R<'a> {
        fn enter(&mut self, key: &str, _: &str) {
            let k = self.path.key(key);
            let sub = match self.get(key) {
                Some(toml::Value::Table(t)) => Some(t),
                Some(other) => {
                    self.errors.push(ParamError::WrongType { key: k, expected: "a table".into(), found: other.type_str() });
                    None
                }
                None => None,
            };
            self.path.0.push(key.to_string());
            self.stack.push(sub);
            self.seen.push(Vec::new());
        }
        fn leave(&mut self) {
            let t = self.stack.pop().unwrap();
            let seen = self.seen.pop().unwrap();
            if let Some(t) = t {
                for k in t.keys() {
                    if !seen.contains(k) {
                        self.errors.push(ParamError::UnknownKey(self.path.key(k)));
                    }
                }
            }
            self.path.0.pop();
        }
        fn real(&mut self, key: &str, value: &mut f64, meta: &Meta) {
            if let Some(v) = self.get(key) {
                let k = self.path.key(key);
                if let Some(x) = self.number(&k, v, meta) {
                    *value = x;
                }
            }
        }
        fn table(&mut self, key: &str, value: &mut Vec<f64>, meta: &Meta) {
            if let Some(v) = self.get(key) {
                let k = self.path.key(key);
                match v {
                    toml::Value::Array(a) => {
                        let mut out = Vec::with_capacity(a.len());
                        for (i, e) in a.iter().enumerate() {
                            if let Some(x) = self.number(&format!("{k}[{}]", i + 1), e, meta) {
                                out.push(x);
                            }
                        }
                        if out.len() == a.len() {
                            *value = out;
                        }
                    }
                    other => self.errors.push(ParamError::WrongType { key: k, expected: "an array of numbers".into(), found: other.type_str() }),
                }
            }
        }
        fn flag(&mut self, key: &str, value: &mut bool, _: &Meta) {
            if let Some(v) = self.get(key) {
                match v {
                    toml::Value::Boolean(b) => *value = *b,
                    other => {
                        let k = self.path.key(key);
                        self.errors.push(ParamError::WrongType { key: k, expected: "true or false".into(), found: other.type_str() })
                    }
                }
            }
        }
        fn text(&mut self, key: &str, value: &mut String, _: &Meta) {
            if let Some(v) = self.get(key) {
                match v {
                    toml::Value::String(s) => *value = s.clone(),
                    other => {
                        let k = self.path.key(key);
                        self.errors.push(ParamError::WrongType { key: k, expected: "a string".into(), found: other.type_str() })
                    }
                }
            }
        }
    }
    let mut r = R { path: Path::default(), stack: vec![Some(table)], seen: vec![Vec::new()], errors: Vec::new() };
    p.visit(&mut r);
    // Unknown keys at the top level.
    let seen = r.seen.pop().unwrap();
    for k in table.keys() {
        if !seen.contains(k) {
            r.errors.push(ParamError::UnknownKey(k.clone()));
        }
    }
    match r.errors.len() {
        0 => p.check().map_err(ParamError::Relation),
        1 => Err(r.errors.remove(0)),
        _ => Err(ParamError::Several(r.errors)),
    }
}

/// Writes the tree as a TOML document, every parameter preceded by its description, unit and bounds.
/// A group's own keys are written before its sub-tables (TOML cannot reopen a table).
pub fn to_documented_toml(p: &mut dyn Params, header: &str) -> String {
    #[derive(Default)]
    struct Node {
        path: String,
        doc: String,
        lines: String,
        children: Vec<Node>,
    }
    struct W {
        stack: Vec<Node>,
    }
    impl W {
        fn line(&mut self, key: &str, value: String, meta: &Meta, range: bool) {
            let out = &mut self.stack.last_mut().unwrap().lines;
            if range {
                let _ = writeln!(out, "# {} [{}] (range {} .. {})", meta.doc, meta.unit, meta.min, meta.max);
            } else {
                let _ = writeln!(out, "# {}", meta.doc);
            }
            let _ = writeln!(out, "{key} = {value}");
        }
    }
    impl Visitor for W {
        fn enter(&mut self, key: &str, doc: &str) {
            let parent = &self.stack.last().unwrap().path;
            let path = if parent.is_empty() { key.to_string() } else { format!("{parent}.{key}") };
            self.stack.push(Node { path, doc: doc.to_string(), ..Default::default() });
        }
        fn leave(&mut self) {
            let node = self.stack.pop().unwrap();
            self.stack.last_mut().unwrap().children.push(node);
        }
        fn real(&mut self, key: &str, value: &mut f64, meta: &Meta) {
            self.line(key, fmt_real(*value), meta, true);
        }
        fn table(&mut self, key: &str, value: &mut Vec<f64>, meta: &Meta) {
            let items: Vec<String> = value.iter().map(|x| fmt_real(*x)).collect();
            self.line(key, format!("[{}]", items.join(", ")), meta, true);
        }
        fn flag(&mut self, key: &str, value: &mut bool, meta: &Meta) {
            self.line(key, value.to_string(), meta, false);
        }
        fn text(&mut self, key: &str, value: &mut String, meta: &Meta) {
            // The toml crate's own quoting: any text is a valid TOML string (Rust's Debug escapes are not TOML).
            self.line(key, toml::Value::String(value.clone()).to_string(), meta, false);
        }
    }
    fn write(node: &Node, out: &mut String) {
        if !node.path.is_empty() {
            let _ = write!(out, "\n# {}\n[{}]\n", node.doc, node.path);
        }
        out.push_str(&node.lines);
        for c in &node.children {
            write(c, out);
        }
    }
    let mut w = W { stack: vec![Node::default()] };
    p.visit(&mut w);
    let mut out = String::new();
    for l in header.lines() {
        let _ = writeln!(out, "# {l}");
    }
    write(&w.stack[0], &mut out);
    out
}

/// A real printed so that TOML reads it back as a float, exactly.
fn fmt_real(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    params! {
        /// Inner.
        pub struct Inner {
            k: f64 = 2.0 => real("N/m", 0.0, 10.0, "stiffness"),
            pts: Vec<f64> = vec![1.0, 2.0] => table("m", -5.0, 5.0, "points"),
        }
    }
    params! {
        /// Outer.
        pub struct Outer {
            m: f64 = 1.0 => real("kg", 0.1, 100.0, "mass"),
            on: bool = true => flag("", 0.0, 1.0, "switch"),
            inner: Inner = Inner::default() => group("inner group"),
        }
    }

    #[test]
    fn documented_toml_round_trips() {
        let mut o = Outer::default();
        o.inner.k = 3.25;
        let text = to_documented_toml(&mut o, "test");
        let table: toml::Table = text.parse().unwrap();
        let mut back = Outer::default();
        from_toml(&mut back, &table).unwrap();
        assert_eq!(back, o);
    }

    #[test]
    fn unknown_keys_and_bounds_are_named() {
        let table: toml::Table = "m = -1.0\nbogus = 1\n[inner]\nkk = 2".parse().unwrap();
        let err = from_toml(&mut Outer::default(), &table).unwrap_err();
        let ParamError::Several(all) = &err else { panic!("{err}") };
        assert!(matches!(&all[0], ParamError::OutOfRange { key, value, .. } if key == "m" && *value == -1.0), "{err}");
        assert!(all.contains(&ParamError::UnknownKey("inner.kk".into())) && all.contains(&ParamError::UnknownKey("bogus".into())), "{err}");
        assert!(err.to_string().contains("m = -1 is outside its physical range [0.1, 100] kg"), "{err}");
    }

    #[test]
    fn flat_keys_address_table_elements() {
        let mut o = Outer::default();
        let flat = flatten(&mut o);
        let keys: Vec<_> = flat.iter().map(|f| f.key.as_str()).collect();
        assert_eq!(keys, ["m", "on", "inner.k", "inner.pts[1]", "inner.pts[2]"]);
        set_flat(&mut o, "inner.pts[2]", 4.0).unwrap();
        assert_eq!(o.inner.pts[1], 4.0);
        assert!(set_flat(&mut o, "inner.pts[3]", 1.0).is_err());
        assert!(matches!(set_flat(&mut o, "inner.k", 11.0), Err(ParamError::OutOfRange { max: 10.0, .. })));
        assert_eq!(set_flat(&mut o, "on", 0.5), Err(ParamError::NotASwitch { key: "on".into(), value: 0.5 }));
    }
}
