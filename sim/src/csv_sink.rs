//! The runner's CSV rows: one per sample, at full round-trip precision.

use std::io::Write;
use tank_impedance_core::{Sample, Step};

/// Writes one CSV row per sample: `time,x,v,x_d,v_d,e,F_tau,F_ext,T,x_t,sigma,valve`
/// (vectors as `x[1]..x[N]` when N > 1). Numbers are printed at full
/// round-trip precision; a controller without a tank leaves `T`, `x_t` and
/// `sigma` empty.
pub struct CsvSink<W: Write> {
    writer: csv::Writer<W>,
    fields: Vec<String>,
    /// Write every `every`-th sample (1: all); the last one is always written.
    every: usize,
    seen: usize,
    /// The last sample, when it was skipped.
    pending: bool,
}

impl<W: Write> CsvSink<W> {
    pub fn new(out: W, n: usize) -> csv::Result<Self> {
        let mut writer = csv::Writer::from_writer(out);
        let mut header = vec!["time".to_string()];
        for name in ["x", "v", "x_d", "v_d", "e", "F_tau", "F_ext"] {
            if n == 1 {
                header.push(name.into());
            } else {
                header.extend((1..=n).map(|i| format!("{name}[{i}]")));
            }
        }
        header.extend(["T", "x_t", "sigma", "valve"].map(String::from));
        writer.write_record(&header)?;
        Ok(Self {
            writer,
            fields: Vec::with_capacity(header.len()),
            every: 1,
            seen: 0,
            pending: false,
        })
    }

    /// Keeps only every `every`-th row (and the last), for smaller files.
    pub fn every(mut self, every: usize) -> Self {
        self.every = every.max(1);
        self
    }

    pub fn row<const N: usize>(&mut self, s: &Sample<N>, o: &Step<N>) -> csv::Result<()> {
        fn num(v: f64) -> String {
            format!("{v:?}") // shortest representation that parses back to the same f64
        }
        self.fields.clear();
        self.fields.push(num(s.t));
        for v in [&s.x, &s.v, &s.x_d, &s.v_d, o.e(), o.f_tau(), &s.f_ext] {
            self.fields.extend(v.iter().map(|&x| num(x)));
        }
        for v in [o.tank_energy(), o.x_t(), o.sigma()] {
            self.fields.push(v.map(num).unwrap_or_default());
        }
        self.fields.push(num(o.valve()));
        self.seen += 1;
        self.pending = (self.seen - 1) % self.every != 0;
        if self.pending {
            return Ok(());
        }
        self.writer.write_record(&self.fields)
    }

    pub fn finish(mut self) -> std::io::Result<()> {
        if self.pending {
            self.writer.write_record(&self.fields)?;
        }
        self.writer.flush()
    }
}
