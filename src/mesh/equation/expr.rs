//! The expression language of typed objects: exmex's parser and flattened evaluator over
//! complex numbers (num-complex), so one language serves real parameters (surfaces,
//! curves: the real part is taken) and complex functions (`complex:`).
//!
//! exmex gives identifiers that are not operators to the expression as variables; the
//! caller says which variables an object may use, and any other is an error naming it.
//! Its unary operators bind tighter than binary ones (`-u^2` is `(-u)^2`): the README says
//! so, and `-(u^2)` is the way to write the other.

use exmex::{BinOp, Express, FlatEx, MakeOperators, MatchLiteral, Operator};
use num_complex::Complex64;

/// A complex number, as expressions compute.
pub type C = Complex64;

/// The operators and constants of the language.
#[derive(Clone, Debug)]
pub struct ComplexOps;

/// A power whose exponent is a whole real number is repeated multiplication (exact for
/// z², and defined at z = 0), any other the principal branch.
fn power(a: C, b: C) -> C {
    if b.im == 0.0 && b.re.fract() == 0.0 && b.re.abs() <= 64.0 {
        a.powi(b.re as i32)
    } else if a == C::new(0.0, 0.0) {
        C::new(0.0, 0.0)
    } else {
        a.powc(b)
    }
}

impl MakeOperators<C> for ComplexOps {
    fn make<'a>() -> Vec<Operator<'a, C>> {
        let bin = |apply: fn(C, C) -> C, prio, is_commutative| BinOp {
            apply,
            prio,
            is_commutative,
        };
        vec![
            Operator::make_bin("^", bin(power, 4, false)),
            Operator::make_bin("*", bin(|a, b| a * b, 2, true)),
            Operator::make_bin("/", bin(|a, b| a / b, 3, false)),
            Operator::make_bin_unary("+", bin(|a, b| a + b, 0, true), |a| a),
            Operator::make_bin_unary("-", bin(|a, b| a - b, 1, false), |a| -a),
            Operator::make_unary("sqrt", |a| a.sqrt()),
            Operator::make_unary("exp", |a| a.exp()),
            Operator::make_unary("log", |a| a.ln()),
            Operator::make_unary("ln", |a| a.ln()),
            Operator::make_unary("sin", |a| a.sin()),
            Operator::make_unary("cos", |a| a.cos()),
            Operator::make_unary("tan", |a| a.tan()),
            Operator::make_unary("sinh", |a| a.sinh()),
            Operator::make_unary("cosh", |a| a.cosh()),
            Operator::make_unary("tanh", |a| a.tanh()),
            Operator::make_unary("conj", |a| a.conj()),
            Operator::make_unary("abs", |a| C::new(a.norm(), 0.0)),
            Operator::make_unary("arg", |a| C::new(a.arg(), 0.0)),
            Operator::make_unary("re", |a| C::new(a.re, 0.0)),
            Operator::make_unary("im", |a| C::new(a.im, 0.0)),
            Operator::make_constant("pi", C::new(std::f64::consts::PI, 0.0)),
            Operator::make_constant("tau", C::new(std::f64::consts::TAU, 0.0)),
            Operator::make_constant("e", C::new(std::f64::consts::E, 0.0)),
            Operator::make_constant("i", C::new(0.0, 1.0)),
        ]
    }
}

/// Real literals: `2`, `0.5`, `.5`, `1e-3`.
#[derive(Clone, Debug)]
pub struct RealLiteral;

impl MatchLiteral for RealLiteral {
    fn is_literal(text: &str) -> Option<&str> {
        let bytes = text.as_bytes();
        let mut end = 0;
        let digits = |from: usize| {
            bytes[from..]
                .iter()
                .take_while(|b| b.is_ascii_digit())
                .count()
        };
        end += digits(end);
        if bytes.get(end) == Some(&b'.') {
            end += 1 + digits(end + 1);
        }
        if end == 0 || (end == 1 && bytes[0] == b'.') {
            return None;
        }
        if matches!(bytes.get(end), Some(b'e' | b'E')) {
            let sign = usize::from(matches!(bytes.get(end + 1), Some(b'+' | b'-')));
            let exp = digits(end + 1 + sign);
            if exp > 0 {
                end += 1 + sign + exp;
            }
        }
        text.get(..end)
    }
}

/// A parsed expression.
pub type Expr = FlatEx<C, ComplexOps, RealLiteral>;

/// Why a formula was refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ExprError {
    /// exmex could not parse it.
    #[error("cannot read the formula {formula:?}: {why}")]
    Syntax {
        /// The formula.
        formula: String,
        /// exmex's reason.
        why: String,
    },
    /// It names a variable the object does not have.
    #[error("unknown variable or function '{name}' in {formula:?}: {allowed}")]
    UnknownVariable {
        /// The name.
        name: String,
        /// The formula.
        formula: String,
        /// What may be used.
        allowed: String,
    },
}

/// The functions the language has, for the message naming one it has not.
const FUNCTIONS: [&str; 15] = [
    "sqrt", "exp", "log", "ln", "sin", "cos", "tan", "sinh", "cosh", "tanh", "conj", "abs", "arg",
    "re", "im",
];

/// A name called as a function that is none (`foo(z)`), with its place: exmex's own
/// message for it speaks of its parser's internals.
fn unknown_function(formula: &str) -> Result<(), ExprError> {
    let chars: Vec<(usize, char)> = formula.char_indices().collect();
    let mut k = 0;
    while k < chars.len() {
        let (start, c) = chars[k];
        if c.is_alphabetic() || c == '_' {
            let mut end = k;
            while end < chars.len() && (chars[end].1.is_alphanumeric() || chars[end].1 == '_') {
                end += 1;
            }
            let name: String = chars[k..end].iter().map(|(_, c)| *c).collect();
            let next = chars[end..].iter().find(|(_, c)| !c.is_whitespace());
            if next.is_some_and(|(_, c)| *c == '(') && !FUNCTIONS.contains(&name.as_str()) {
                return Err(ExprError::Syntax {
                    formula: formula.to_owned(),
                    why: format!(
                        "unknown function '{name}' at character {} of it (the functions are {})",
                        formula[..start].chars().count() + 1,
                        FUNCTIONS.join(", ")
                    ),
                });
            }
            k = end;
        } else {
            k += 1;
        }
    }
    Ok(())
}

/// A formula in `variables` (in that order when evaluated), compiled once.
#[derive(Clone, Debug)]
pub struct Formula {
    expr: Expr,
    /// For each of the expression's own variables (sorted by exmex), its place in the
    /// caller's order.
    order: Vec<usize>,
}

impl Formula {
    /// Parses `formula`, which may use only `variables`.
    pub fn parse(formula: &str, variables: &[&str]) -> Result<Self, ExprError> {
        unknown_function(formula)?;
        let expr = Expr::parse(formula).map_err(|e| ExprError::Syntax {
            formula: formula.to_owned(),
            why: e.msg().to_owned(),
        })?;
        let order =
            expr.var_names()
                .iter()
                .map(|name| {
                    variables.iter().position(|v| v == name).ok_or_else(|| {
                        ExprError::UnknownVariable {
                            name: name.clone(),
                            formula: formula.to_owned(),
                            allowed: if variables.is_empty() {
                                "this formula takes no variables".to_owned()
                            } else {
                                format!("the variables here are {}", variables.join(", "))
                            },
                        }
                    })
                })
                .collect::<Result<_, _>>()?;
        Ok(Self { expr, order })
    }

    /// Its value at `values` (in the order of the parse's `variables`); NaN where it has
    /// none (a pole, a bad branch).
    #[must_use]
    pub fn eval(&self, values: &[C]) -> C {
        let arg = |i: usize| values.get(i).copied().unwrap_or_default();
        // Millions of samples: the arguments go on the stack where they fit.
        let mut few = [C::default(); 8];
        let result = if self.order.len() <= few.len() {
            for (slot, &i) in few.iter_mut().zip(&self.order) {
                *slot = arg(i);
            }
            self.expr.eval(&few[..self.order.len()])
        } else {
            let args: Vec<C> = self.order.iter().map(|&i| arg(i)).collect();
            self.expr.eval(&args)
        };
        result.unwrap_or(C::new(f64::NAN, f64::NAN))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(f: &str, vars: &[&str], at: &[C]) -> C {
        Formula::parse(f, vars).expect("parses").eval(at)
    }

    #[test]
    fn complex_arithmetic_and_functions() {
        let z = C::new(0.5, -1.25);
        assert_eq!(eval("z^2", &["z"], &[z]), z * z);
        assert_eq!(eval("z*z - 2*z + 1", &["z"], &[z]), z * z - 2.0 * z + 1.0);
        assert_eq!(eval("1/z", &["z"], &[z]), 1.0 / z);
        assert_eq!(eval("conj(z)", &["z"], &[z]), z.conj());
        assert_eq!(eval("exp(i*pi)", &[], &[]).re, -1.0);
        assert!((eval("sqrt(z)^2", &["z"], &[z]) - z).norm() < 1e-12);
        assert_eq!(eval("2.5e1", &[], &[]).re, 25.0);
        // u and v arrive in the caller's order, whatever exmex's own order.
        assert_eq!(
            eval("v - u", &["u", "v"], &[C::new(1.0, 0.0), C::new(5.0, 0.0)]).re,
            4.0
        );
    }

    #[test]
    fn unknown_names_and_bad_syntax_are_refused() {
        let e = Formula::parse("cos(u) + x", &["u", "v"]).expect_err("x");
        assert!(e.to_string().contains("'x'"), "{e}");
        assert!(Formula::parse("cos(u", &["u"]).is_err());
        assert!(Formula::parse("foo(u)", &["u"]).is_err());
    }
}
