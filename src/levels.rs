//! The anatomical levels of the chain, named and counted: the bodies (head, 24 vertebrae,
//! pelvis) and the discs between them. Every other module sizes its arrays and names its
//! variables from these; [`crate::subject`] names them as well.

/// Number of rigid bodies: head, 24 vertebrae, pelvis.
pub const BODY_COUNT: usize = 26;
/// Number of discs: disc `j` joins body `j` (above) and body `j + 1` (below).
pub const DISC_COUNT: usize = 25;

/// Bodies, top to bottom.
pub const BODY_NAMES: [&str; BODY_COUNT] = [
    "Head", "C1", "C2", "C3", "C4", "C5", "C6", "C7", "T1", "T2", "T3", "T4", "T5", "T6", "T7",
    "T8", "T9", "T10", "T11", "T12", "L1", "L2", "L3", "L4", "L5", "Pelvis",
];

/// Discs, top to bottom (S1 belongs to the pelvis).
pub const DISC_NAMES: [&str; DISC_COUNT] = [
    "Head_C1", "C1_C2", "C2_C3", "C3_C4", "C4_C5", "C5_C6", "C6_C7", "C7_T1", "T1_T2", "T2_T3",
    "T3_T4", "T4_T5", "T5_T6", "T6_T7", "T7_T8", "T8_T9", "T9_T10", "T10_T11", "T11_T12", "T12_L1",
    "L1_L2", "L2_L3", "L3_L4", "L4_L5", "L5_S1",
];

/// "Head and C1", "L5 and S1 (pelvis)": the two levels disc `disc` joins.
pub fn between(disc: usize) -> String {
    let (upper, lower) = DISC_NAMES[disc]
        .split_once('_')
        .unwrap_or((DISC_NAMES[disc], ""));
    let pelvis = if disc + 2 == BODY_COUNT {
        " (pelvis)"
    } else {
        ""
    };
    format!("{upper} and {lower}{pelvis}")
}
