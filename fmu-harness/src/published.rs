//! The published numbers (docs/results.md), as tests read them: the page's
//! text, its markdown tables, and a number formatted the way a printed one
//! is, so that a test can assert a computed value at the precision it is
//! published with.

use std::sync::OnceLock;

/// The workspace's docs/results.md.
pub fn text() -> &'static str {
    static TEXT: OnceLock<String> = OnceLock::new();
    TEXT.get_or_init(|| {
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/results.md"))
            .expect("docs/results.md")
    })
}

/// The rows of the markdown table whose header line starts with `header`,
/// each a list of trimmed cells.
pub fn table(header: &str) -> Vec<Vec<String>> {
    let mut lines = text().lines().skip_while(|l| !l.starts_with(header));
    assert!(
        lines.next().is_some(),
        "docs/results.md has no table starting with {header:?}"
    );
    lines
        .skip(1) // |---|
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim()
                .trim_matches('|')
                .split(" | ")
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect()
}

/// `v` formatted the way `printed` is: the same number of decimals, in
/// scientific notation if `printed` is. The page's minus sign may be U+2212.
pub fn like(printed: &str, v: f64) -> String {
    let p = printed.trim().replace('\u{2212}', "-");
    let decimals = |m: &str| m.split('.').nth(1).map_or(0, str::len);
    match p.find('e') {
        Some(at) => format!("{v:.d$e}", d = decimals(&p[..at])),
        None => format!("{v:.d$}", d = decimals(&p)),
    }
}
