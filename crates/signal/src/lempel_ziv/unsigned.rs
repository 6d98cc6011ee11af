//! The unsigned integer types that hold symbol codes and suffix-array
//! entries: `u8` for the symbols of the crate's symbolisations, `u32` for
//! positions in texts shorter than 2³² − 1, `u64` beyond.

/// An unsigned integer used as a symbol code or as a position in a text.
pub(crate) trait Unsigned: Copy + Ord {
    /// The largest value: an empty slot of an array under construction,
    /// never a position (texts are shorter than it).
    const MAX: Self;

    /// `value` in this type; the caller makes sure it fits.
    fn from_usize(value: usize) -> Self;

    /// This value as an index.
    fn to_usize(self) -> usize;
}

macro_rules! unsigned {
    ($($type:ty),*) => {$(
        impl Unsigned for $type {
            const MAX: Self = <$type>::MAX;

            #[inline]
            fn from_usize(value: usize) -> Self {
                value as $type
            }

            #[inline]
            fn to_usize(self) -> usize {
                self as usize
            }
        }
    )*};
}

unsigned!(u8, u32, u64);
