//! The greedy rules: which action a state's values make greedy, and the tie rules of model §5.

/// The greedy action of one state for the value-based learners: the largest value, ties kept
/// on `current` if it is among the maxima, else the first maximum in action order; `None`
/// (RAND) while no action has been tried or while all values are still equal.
pub fn greedy_of(values: &[f64], tried: bool, current: Option<usize>) -> Option<usize> {
    if !tried {
        return None;
    }
    unrolled_for_five(values, |values| greedy_in(values, current))
}

/// Applies `rule` to one state's action values; for the robot's five actions as an array of
/// known length, so that the compiler unrolls the rule's loop into straight-line selects
/// (other environments take the general loop).
#[inline(always)]
pub(super) fn unrolled_for_five<R>(values: &[f64], rule: impl Fn(&[f64]) -> R) -> R {
    match <&[f64; 5]>::try_from(values) {
        Ok(five) => rule(five),
        Err(_) => rule(values),
    }
}

/// [`greedy_of`] of a tried state.
#[inline(always)]
fn greedy_in(values: &[f64], current: Option<usize>) -> Option<usize> {
    // One pass: the first maximum, and whether every value equals the first.
    let v0 = values[0];
    let (mut max, mut first, mut all_equal) = (v0, 0, true);
    for (i, &v) in values.iter().enumerate().skip(1) {
        all_equal &= v == v0;
        if v > max {
            max = v;
            first = i;
        }
    }
    if all_equal {
        return None;
    }
    match current {
        Some(c) if values[c] == max => Some(c),
        _ => Some(first),
    }
}

/// The paper learner's rule on one state's values (0 for untried actions): the first
/// largest positive value, kept on `current` if it is among the maxima; `None` if no value
/// is positive.
#[inline(always)]
pub(super) fn positive_greedy(values: &[f64], current: Option<usize>) -> Option<usize> {
    let (mut first, mut max) = (0, 0.0);
    for (a, &q) in values.iter().enumerate() {
        if q > max {
            (first, max) = (a, q);
        }
    }
    if max <= 0.0 {
        return None;
    }
    match current {
        Some(c) if values[c] == max => Some(c),
        _ => Some(first),
    }
}
