//! Loops compiled for AVX2 where the processor has it: the same IEEE operations on 8
//! lanes instead of SSE2's 4, so the same bits (Rust never fuses a multiply and an add,
//! and the square root and the comparisons are exact in both), chosen at run time, so
//! that one build runs everywhere.

/// `$vis fn $name(args) -> R` calling `$body(args)` (an `#[inline(always)]` function,
/// so that its loops are compiled into each copy): compiled twice, for SSE2 and for
/// AVX2, the AVX2 copy taken when the processor has it.
#[macro_export]
#[doc(hidden)]
macro_rules! wide_fn {
    ($(#[$m:meta])* $vis:vis fn $name:ident($($a:ident: $t:ty),* $(,)?) $(-> $r:ty)? => $body:path) => {
        $(#[$m])*
        $vis fn $name($($a: $t),*) $(-> $r)? {
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx2")]
                unsafe fn avx2($($a: $t),*) $(-> $r)? {
                    $body($($a),*)
                }
                if std::arch::is_x86_feature_detected!("avx2") {
                    // SAFETY: the processor has AVX2, the only feature `avx2` enables.
                    return unsafe { avx2($($a),*) };
                }
            }
            $body($($a),*)
        }
    };
}

#[cfg(test)]
mod tests {
    use crate::math::exp;

    #[inline(always)]
    fn body(xs: &[f32], out: &mut [f32]) {
        for (o, &x) in out.iter_mut().zip(xs) {
            *o = exp(x * 0.5) * (x * x + 1.0).sqrt();
        }
    }

    crate::wide_fn!(fn wide(xs: &[f32], out: &mut [f32]) => body);

    #[test]
    fn wide_loops_give_the_same_bits() {
        let xs: Vec<f32> = (0..100_003).map(|i| -190.0 + i as f32 * 3.79e-3).collect();
        let (mut narrow, mut wide_out) = (vec![0.0; xs.len()], vec![0.0; xs.len()]);
        body(&xs, &mut narrow);
        wide(&xs, &mut wide_out);
        let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&narrow), bits(&wide_out));
    }
}
