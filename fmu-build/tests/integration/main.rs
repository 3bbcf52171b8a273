//! The packager as a user runs it, in one test binary: its options, and two
//! builds giving byte-identical packages.

mod options;
mod reproducible;
