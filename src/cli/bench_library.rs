//! `hyperarc bench --library`: how long every form of the library takes to build (the
//! median of five), family by family, as a Markdown table. No GPU is needed.

use std::time::Instant;

use crate::mesh;

/// Prints the table.
pub fn run() -> anyhow::Result<()> {
    super::output::line("| family | form | V, E, F, C | generate ms (median of 5) |")?;
    super::output::line("|---|---|---|---:|")?;
    for e in mesh::library() {
        let mut times = Vec::with_capacity(5);
        let mut built = mesh::builtin(&e.name)?;
        for _ in 0..5 {
            let t = Instant::now();
            built = mesh::builtin(&e.name)?;
            times.push(t.elapsed().as_secs_f64() * 1e3);
        }
        let ms = super::bench::median(&mut times);
        super::output::line(&format!(
            "| {} | {} | {}, {}, {}, {} | {ms:.2} |",
            e.family,
            e.name,
            built.vertices().len(),
            built.edges().len(),
            built.faces().len(),
            built.cells().len()
        ))?;
    }
    Ok(())
}
