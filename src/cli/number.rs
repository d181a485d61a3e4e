//! Numbers typed on the command line, read so that messages can echo what was typed: a
//! value too large for the type is refused as typed ("1e308"), not after it became `inf`.
//! clap's message already quotes the value, so these reasons do not repeat it.

/// A finite number that fits a 32-bit float.
pub fn f32_arg(text: &str) -> Result<f32, String> {
    let x = f64_arg(text)?;
    if x.abs() > f64::from(f32::MAX) {
        return Err("beyond the largest 32-bit number (±3.4e38)".to_owned());
    }
    Ok(x as f32)
}

/// A finite number.
pub fn f64_arg(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        Ok(_) => Err("not a finite number".to_owned()),
        Err(_) => Err("not a number".to_owned()),
    }
}

/// The parser of a [`Named`](crate::scene::Named) enum: its names are the possible
/// values clap lists in help and in errors.
pub fn named<T: crate::scene::Named + Send + Sync>()
-> impl clap::builder::TypedValueParser<Value = T> {
    use clap::builder::TypedValueParser as _;
    let names: Vec<&'static str> = T::NAMES.iter().map(|(n, _)| *n).collect();
    clap::builder::PossibleValuesParser::new(names).try_map(|s| T::from_name(&s))
}
