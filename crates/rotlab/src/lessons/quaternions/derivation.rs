//! The derivation of §3.2, line by line: from i² = j² = k² = ijk = −1 to every product of two
//! units. Data only; the lesson shows it a step at a time.

/// One line of the derivation: the equation and the rule that gives it.
pub struct Line {
    pub eq: &'static str,
    pub rule: &'static str,
    /// A product this line concludes, checked with rotmath: indices into [1, i, j, k].
    pub check: Option<(usize, usize)>,
}

pub const DERIVATION: &[Line] = &[
    Line {
        eq: "i² = j² = k² = ijk = −1",
        rule: "Hamilton's definition (§3.1)",
        check: None,
    },
    Line {
        eq: "ijk = k²",
        rule: "both sides equal −1",
        check: None,
    },
    Line {
        eq: "ijk·k = k²·k",
        rule: "multiply both sides by k on the right",
        check: None,
    },
    Line {
        eq: "ij(−1) = (−1)k",
        rule: "group (associativity, §3.2.3); k·k = k² = −1",
        check: None,
    },
    Line {
        eq: "ij = k",
        rule: "divide both sides by −1 (reals commute, §3.2.1)",
        check: Some((1, 2)),
    },
    Line {
        eq: "ijk = i²",
        rule: "both sides equal −1",
        check: None,
    },
    Line {
        eq: "i·ijk = i·i²",
        rule: "multiply both sides by i on the left",
        check: None,
    },
    Line {
        eq: "(−1)jk = i(−1)",
        rule: "i·i = i² = −1",
        check: None,
    },
    Line {
        eq: "jk = i",
        rule: "divide both sides by −1",
        check: Some((2, 3)),
    },
    Line {
        eq: "k·k = k·ij",
        rule: "multiply ij = k by k on the left",
        check: None,
    },
    Line {
        eq: "kij·j = k²·j",
        rule: "multiply both sides by j on the right",
        check: None,
    },
    Line {
        eq: "ki(−1) = (−1)j",
        rule: "j·j = j² = −1 and k² = −1",
        check: None,
    },
    Line {
        eq: "ki = j",
        rule: "divide both sides by −1",
        check: Some((3, 1)),
    },
    Line {
        eq: "ji = j(jk) = j²k = −k",
        rule: "substitute i = jk, then j² = −1",
        check: Some((2, 1)),
    },
    Line {
        eq: "kj = (ij)j = ij² = −i",
        rule: "substitute k = ij, then j² = −1",
        check: Some((3, 2)),
    },
    Line {
        eq: "ik = i(ij) = i²j = −j",
        rule: "substitute k = ij, then i² = −1",
        check: Some((1, 3)),
    },
    Line {
        eq: "ij = k, jk = i, ki = j  but  ji = −k, kj = −i, ik = −j",
        rule: "the order matters: quaternion multiplication does not commute",
        check: None,
    },
];
