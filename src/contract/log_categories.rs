//! The log categories every FMU declares in modelDescription.xml and logs in.

/// (name, description), in the order of the declaration; the last one enables all.
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    ("logStatusError", "errors: the call failed and why"),
    (
        "logStatusWarning",
        "warnings: singularities, joint limits, clipped values",
    ),
    ("logEvents", "state changes of the instance"),
    ("logAll", "everything"),
];
