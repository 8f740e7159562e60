//! Messages from the FMU to the importer through its `fmi2CallbackLogger` (FMI 2.0 §2.1.5, fmi2Instantiate
//! `functions->logger` and `loggingOn`; §2.1.4 fmi2SetDebugLogging; §2.2.4 `<LogCategories>`).
//!
//! - The importer's logger is C-variadic. It is always called as
//!   `logger(componentEnvironment, instanceName, status, category, "%s", message)`, never with the message as
//!   the format string, so a '%' in a message (a path, a unit) is harmless.
//! - Which messages are forwarded: a message with status fmi2Discard, fmi2Error or fmi2Fatal is always
//!   forwarded (it says why a call failed, also with loggingOn = false); any other message only when debug
//!   logging is on and its category (or "logAll") is enabled.
//! - fmi2SetDebugLogging(on, n = 0, …) switches debug logging on/off for all categories;
//!   (fmi2True, n > 0, names) enables exactly the named categories; (fmi2False, n > 0, names) disables the
//!   named ones. Unknown names are an error.
//! - A NULL logger function is accepted (nothing is logged); interior NULs in messages are replaced by "\0".
//! - [`Logger::capture`] keeps the forwarded records in memory, for tests.

use super::status::Status;
use fmi_sys::fmi2 as c;
use std::ffi::{CStr, CString};

/// The log categories of every FMU of this crate, with their descriptions, in the order the
/// modelDescription.xml `<LogCategories>` lists them.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusError", "Calls that return fmi2Error or fmi2Fatal: the reason (always reported)"),
    ("logStatusWarning", "fmi2Warning, and fmi2Discard (a step the model could not complete; always reported)"),
    ("logEvents", "Life cycle: instantiation, experiment set-up, initialisation, termination, reset, FMU state get/set"),
    ("logAll", "Everything, including a trace of every step and set call"),
];

/// One category of [`LOG_CATEGORIES`]; the discriminant is the index there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    StatusError = 0,
    StatusWarning = 1,
    Events = 2,
    All = 3,
}

impl Category {
    pub const EVERY: [Category; 4] = [Category::StatusError, Category::StatusWarning, Category::Events, Category::All];

    pub fn name(self) -> &'static str {
        LOG_CATEGORIES[self as usize].0
    }

    fn c_name(self) -> &'static CStr {
        match self {
            Category::StatusError => c"logStatusError",
            Category::StatusWarning => c"logStatusWarning",
            Category::Events => c"logEvents",
            Category::All => c"logAll",
        }
    }

    pub fn from_name(name: &str) -> Option<Category> {
        Category::EVERY.into_iter().find(|c| c.name() == name)
    }

    /// The category a message of this status is filed under when none is more specific.
    pub fn for_status(status: Status) -> Category {
        match status {
            Status::Error | Status::Fatal => Category::StatusError,
            Status::Warning | Status::Discard => Category::StatusWarning,
            Status::Ok => Category::Events,
        }
    }

    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

const ALL_BITS: u8 = 0b1111;

/// A forwarded message (kept by [`Logger::capture`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub status: Status,
    pub category: Category,
    pub message: String,
}

enum Sink {
    Null,
    Callbacks(c::fmi2CallbackFunctions),
    Capture(Vec<Record>),
}

/// The logger of one instance: where messages go, and the debug-logging switches.
pub struct Logger {
    instance_name: CString,
    sink: Sink,
    logging_on: bool,
    enabled: u8,
}

fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).expect("NULs replaced")
}

/// fmi2SetDebugLogging categories this FMU does not define (its message lists the ones it does).
#[derive(Debug, Clone, PartialEq)]
pub struct UnknownCategories(pub Vec<String>);

impl std::error::Error for UnknownCategories {}

impl std::fmt::Display for UnknownCategories {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let quoted: Vec<String> = self.0.iter().map(|n| format!("'{n}'")).collect();
        let known: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
        let plural = if self.0.len() == 1 { "y" } else { "ies" };
        write!(f, "unknown log categor{plural} {} (known: {})", quoted.join(", "), known.join(", "))
    }
}

impl Logger {
    /// Logs through the importer's callbacks (copied by value; `logger` may be NULL).
    pub fn from_callbacks(instance_name: &str, functions: c::fmi2CallbackFunctions, logging_on: bool) -> Logger {
        Logger::with_sink(instance_name, Sink::Callbacks(functions), logging_on)
    }

    /// Logs nowhere.
    pub fn null(instance_name: &str) -> Logger {
        Logger::with_sink(instance_name, Sink::Null, false)
    }

    /// Keeps the forwarded records in memory ([`Logger::records`]); for tests.
    pub fn capture(instance_name: &str, logging_on: bool) -> Logger {
        Logger::with_sink(instance_name, Sink::Capture(Vec::new()), logging_on)
    }

    fn with_sink(instance_name: &str, sink: Sink, logging_on: bool) -> Logger {
        Logger { instance_name: to_cstring(instance_name), sink, logging_on, enabled: ALL_BITS }
    }

    /// The records kept by a capture logger (empty for the others).
    pub fn records(&self) -> &[Record] {
        match &self.sink {
            Sink::Capture(v) => v,
            _ => &[],
        }
    }

    pub fn logging_on(&self) -> bool {
        self.logging_on
    }

    /// Whether a message of `category` below fmi2Discard would be forwarded.
    pub fn enabled(&self, category: Category) -> bool {
        self.logging_on && self.enabled & (category.bit() | Category::All.bit()) != 0
    }

    /// fmi2SetDebugLogging (see the module doc). Err names the unknown categories; nothing changes then.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), UnknownCategories> {
        let mut bits = 0u8;
        let mut unknown = Vec::new();
        for name in categories {
            match Category::from_name(name) {
                Some(c) => bits |= c.bit(),
                None => unknown.push(name.to_string()),
            }
        }
        if !unknown.is_empty() {
            return Err(UnknownCategories(unknown));
        }
        match (on, categories.is_empty()) {
            (true, true) => {
                self.logging_on = true;
                self.enabled = ALL_BITS;
            }
            (false, true) => self.logging_on = false,
            (true, false) => {
                self.logging_on = true;
                self.enabled = bits;
            }
            (false, false) => {
                self.enabled &= !bits;
                if self.enabled == 0 {
                    self.logging_on = false;
                }
            }
        }
        Ok(())
    }

    /// Forwards `message` if the rules of the module doc allow it.
    pub fn log(&mut self, status: Status, category: Category, message: &str) {
        if status < Status::Discard && !self.enabled(category) {
            return;
        }
        match &mut self.sink {
            Sink::Null => {}
            Sink::Capture(v) => v.push(Record { status, category, message: message.to_string() }),
            Sink::Callbacks(f) => {
                if let Some(logger) = f.logger {
                    let msg = to_cstring(message);
                    // SAFETY: the importer's logger, called with the signature of fmi2CallbackLogger and a
                    // "%s" format consuming exactly the one vararg; all strings are NUL-terminated and live
                    // for the duration of the call.
                    unsafe {
                        logger(f.componentEnvironment, self.instance_name.as_ptr(), status.to_fmi2(), category.c_name().as_ptr(), c"%s".as_ptr(), msg.as_ptr())
                    }
                }
            }
        }
    }

    /// An error message (category logStatusError, always forwarded).
    pub fn error(&mut self, message: &str) {
        self.log(Status::Error, Category::StatusError, message);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn categories_agree_with_the_table() {
        assert_eq!(Category::EVERY.len(), LOG_CATEGORIES.len());
        for c in Category::EVERY {
            assert_eq!(c.c_name().to_str().unwrap(), c.name());
            assert_eq!(Category::from_name(c.name()), Some(c));
        }
    }

    #[test]
    fn errors_are_forwarded_with_logging_off_debug_messages_are_not() {
        let mut l = Logger::capture("i", false);
        l.log(Status::Ok, Category::Events, "event");
        l.log(Status::Warning, Category::StatusWarning, "warn");
        l.log(Status::Discard, Category::StatusWarning, "discard");
        l.error("err");
        let msgs: Vec<&str> = l.records().iter().map(|r| r.message.as_str()).collect();
        assert_eq!(msgs, ["discard", "err"]);
    }

    #[test]
    fn set_debug_logging_categories() {
        let mut l = Logger::capture("i", false);
        l.set_debug_logging(true, &[]).unwrap();
        assert!(l.enabled(Category::Events) && l.enabled(Category::StatusWarning));
        l.set_debug_logging(true, &["logEvents"]).unwrap();
        assert!(l.enabled(Category::Events) && !l.enabled(Category::StatusWarning));
        l.set_debug_logging(true, &["logAll"]).unwrap();
        assert!(l.enabled(Category::StatusWarning));
        l.set_debug_logging(false, &["logAll"]).unwrap();
        assert!(!l.logging_on());
        l.set_debug_logging(true, &["logEvents", "logStatusWarning"]).unwrap();
        l.set_debug_logging(false, &["logEvents"]).unwrap();
        assert!(!l.enabled(Category::Events) && l.enabled(Category::StatusWarning));
        let e = l.set_debug_logging(true, &["logEvents", "bogus"]).unwrap_err();
        assert_eq!(e, UnknownCategories(vec!["bogus".into()]));
        let message = e.to_string();
        assert!(message.contains("'bogus'") && message.contains("logStatusError"), "{message}");
        assert!(!l.enabled(Category::Events), "unchanged after an error");
        l.set_debug_logging(false, &[]).unwrap();
        l.log(Status::Ok, Category::Events, "dropped");
        assert!(l.records().is_empty());
    }

    #[test]
    fn interior_nul_and_percent_do_not_panic() {
        let mut l = Logger::from_callbacks(
            "a\0b",
            c::fmi2CallbackFunctions { logger: None, allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: std::ptr::null_mut() },
            true,
        );
        l.error("x\0y %s %n");
        let mut cap = Logger::capture("i", true);
        cap.error("x\0y");
        assert_eq!(cap.records()[0].message, "x\0y");
        assert_eq!(to_cstring("x\0y").as_bytes(), b"x\\0y");
    }
}
