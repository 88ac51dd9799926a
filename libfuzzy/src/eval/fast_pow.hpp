// SPDX-License-Identifier: MIT
#pragma once

// xʸ for the Bell membership, inline: a table logarithm (in units of ln 2 / 128, held in two parts so that
// y·log x keeps its bits when it is large) feeding the table exponential of fast_exp.hpp.

#include "eval/fast_exp.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace fuzzy::eval {

namespace pow_detail {

/// For c = 1 + j/128 (j = 0..128): (128 / ln 2) / c rounded to double, and 128·log₂ c split into a
/// multiple of 2⁻¹⁵ less 128·1023 (the exponent's bias, so that adding 128·(biased exponent) gives
/// 128·log₂ of 2ᵉ·c exactly) and the rest. Computed with 200-bit arithmetic (mpmath).
struct Entry {
    double scaled_inverse, log_hi, log_lo;
};

inline constexpr Entry table[129] = {
    {0x1.71547652b82fep+7, -0x1.ff80000000000p+16, 0.0},
    {0x1.6e7787442fd04p+7, -0x1.ff7e901a00000p+16, -0x1.e9221ef5d00e4p-17},
    {0x1.6ba5ded75ac4dp+7, -0x1.ff7d230e00000p+16, 0x1.a170b48a629b9p-17},
    {0x1.68df3af111c54p+7, -0x1.ff7bb8cc00000p+16, 0x1.d5133412ed814p-18},
    {0x1.66235b77002e7p+7, -0x1.ff7a514c00000p+16, 0x1.bac77ec3989b0p-17},
    {0x1.6372023c5c923p+7, -0x1.ff78ec8200000p+16, 0x1.5c8555af7a7c8p-17},
    {0x1.60caf2ef7e44bp+7, -0x1.ff778a6400000p+16, 0x1.3f453f35679efp-18},
    {0x1.5e2df3084471bp+7, -0x1.ff762ae800000p+16, -0x1.16c071e93fd97p-20},
    {0x1.5b9ac9b743f0dp+7, -0x1.ff74ce0400000p+16, -0x1.0536ece98333bp-17},
    {0x1.59113fd5b1b17p+7, -0x1.ff7373b000000p+16, 0x1.6e46335aae723p-17},
    {0x1.56911fd6002c7p+7, -0x1.ff721bde00000p+16, -0x1.bf5254459c4d4p-17},
    {0x1.541a35b526d93p+7, -0x1.ff70c68a00000p+16, 0x1.17fa5b21cbdb6p-21},
    {0x1.51ac4eec8b247p+7, -0x1.ff6f73a800000p+16, 0x1.19b4f3c72c4f8p-17},
    {0x1.4f473a6482e4bp+7, -0x1.ff6e232e00000p+16, -0x1.a2ab5212856ebp-18},
    {0x1.4ceac86768bb6p+7, -0x1.ff6cd51600000p+16, -0x1.d8751e5e0ae0dp-20},
    {0x1.4a96ca953b3e9p+7, -0x1.ff6b895600000p+16, -0x1.9f022cb3b1c5bp-22},
    {0x1.484b13d7c02a9p+7, -0x1.ff6a3fe600000p+16, 0x1.cfdeb43cfd006p-19},
    {0x1.46077857253dbp+7, -0x1.ff68f8be00000p+16, 0x1.a9de04fe53804p-17},
    {0x1.43cbcd6f18b64p+7, -0x1.ff67b3d400000p+16, -0x1.7e87e268116eep-19},
    {0x1.4197e9a453c13p+7, -0x1.ff66712200000p+16, -0x1.f1031e41fa0a6p-17},
    {0x1.3f6ba49a91758p+7, -0x1.ff6530a200000p+16, 0x1.6da7649f7f08fp-19},
    {0x1.3d46d70aed42ep+7, -0x1.ff63f24a00000p+16, 0x1.9bb29bdc81c4ep-17},
    {0x1.3b295abaa3ffep+7, -0x1.ff62b61200000p+16, 0x1.30c965bf23d2dp-18},
    {0x1.39130a7233050p+7, -0x1.ff617bf400000p+16, -0x1.8b195b338360cp-20},
    {0x1.3703c1f4d0ffep+7, -0x1.ff6043ea00000p+16, 0x1.7204d0144751bp-17},
    {0x1.34fb5df83c645p+7, -0x1.ff5f0dea00000p+16, -0x1.227e7fb487e73p-18},
    {0x1.32f9bc1cdb958p+7, -0x1.ff5dd9f000000p+16, -0x1.2967a451a7b48p-18},
    {0x1.30febae62b18bp+7, -0x1.ff5ca7f400000p+16, -0x1.35b83e3eb5ce3p-17},
    {0x1.2f0a39b3764ebp+7, -0x1.ff5b77f000000p+16, -0x1.53c7e319f6e92p-17},
    {0x1.2d1c18b8d7636p+7, -0x1.ff5a49de00000p+16, -0x1.d932a8487642ep-22},
    {0x1.2b3438f87b4a7p+7, -0x1.ff591db600000p+16, -0x1.8ad9909933766p-18},
    {0x1.29527c3c26cacp+7, -0x1.ff57f37400000p+16, 0x1.d8d8224bad97ap-18},
    {0x1.2776c50ef9bfep+7, -0x1.ff56cb1000000p+16, 0x1.2f346e2bf924bp-17},
    {0x1.25a0f6b76ddcfp+7, -0x1.ff55a48400000p+16, -0x1.d9b4a641184f9p-22},
    {0x1.23d0f5318e5ecp+7, -0x1.ff547fcc00000p+16, 0x1.cfdeb43cfd006p-18},
    {0x1.2206a529663b9p+7, -0x1.ff535ce000000p+16, -0x1.b9884591add87p-19},
    {0x1.2041ebf5a27cdp+7, -0x1.ff523bbc00000p+16, -0x1.9317990d43957p-18},
    {0x1.1e82af92668b9p+7, -0x1.ff511c5a00000p+16, -0x1.160413106e405p-17},
    {0x1.1cc8d69c50564p+7, -0x1.ff4ffeb600000p+16, 0x1.8c587150cabaep-17},
    {0x1.1b14484baa4c9p+7, -0x1.ff4ee2c800000p+16, 0x1.cb82c89692d99p-17},
    {0x1.1964ec6fc9491p+7, -0x1.ff4dc88a00000p+16, -0x1.db83a3dd2d353p-17},
    {0x1.17baab6a94976p+7, -0x1.ff4caffc00000p+16, 0x1.c8f11979a5db7p-18},
    {0x1.16156e2c365a4p+7, -0x1.ff4b991400000p+16, 0x1.4fec0a13af882p-20},
    {0x1.14751e2ef2aa9p+7, -0x1.ff4a83d000000p+16, 0x1.e5fc7d238691dp-17},
    {0x1.12d9a57323dc3p+7, -0x1.ff49702800000p+16, -0x1.18efabeb7d722p-20},
    {0x1.1142ee7b5a678p+7, -0x1.ff485e1a00000p+16, -0x1.6186fcf54bbd3p-19},
    {0x1.0fb0e4489f08cp+7, -0x1.ff474da000000p+16, -0x1.4b5a92a606047p-17},
    {0x1.0e237256d5b6cp+7, -0x1.ff463eb600000p+16, -0x1.b7169e0cda8bdp-17},
    {0x1.0c9a84994022dp+7, -0x1.ff45315800000p+16, -0x1.fcd15f101c142p-19},
    {0x1.0b1607771e821p+7, -0x1.ff44258000000p+16, -0x1.5dee4d9d8a273p-18},
    {0x1.0995e7c86d702p+7, -0x1.ff431b2a00000p+16, -0x1.7862acb7ceb98p-17},
    {0x1.081a12d2bfc6bp+7, -0x1.ff42125400000p+16, 0x1.cca38881f4780p-17},
    {0x1.06a2764633554p+7, -0x1.ff410af600000p+16, 0x1.a32c1b3b3864cp-17},
    {0x1.052f003a7f6cdp+7, -0x1.ff40050c00000p+16, -0x1.95f0019518ce0p-17},
    {0x1.03bf9f2c1c437p+7, -0x1.ff3f009600000p+16, 0x1.72f32fe672869p-19},
    {0x1.025441f9823abp+7, -0x1.ff3dfd8c00000p+16, -0x1.b011f855b4988p-19},
    {0x1.00ecd7e080215p+7, -0x1.ff3cfbec00000p+16, 0x1.ac754cb104aeap-23},
    {0x1.ff12a0f74f227p+6, -0x1.ff3bfbb200000p+16, 0x1.8a9e4753d8e6fp-17},
    {0x1.fc53377f9d292p+6, -0x1.ff3afcd800000p+16, -0x1.5786af187a96bp-20},
    {0x1.f99b53f34b8cdp+6, -0x1.ff39ff5c00000p+16, -0x1.846b44ad8a38bp-17},
    {0x1.f6ead796c4570p+6, -0x1.ff39033c00000p+16, 0x1.e95d00de3b514p-18},
    {0x1.f441a454f4101p+6, -0x1.ff38087000000p+16, -0x1.678bf6cdedf51p-17},
    {0x1.f19f9cbae7ffdp+6, -0x1.ff370ef800000p+16, -0x1.5ec6c1bfbf89ap-17},
    {0x1.ef04a3f38faa1p+6, -0x1.ff3616d000000p+16, 0x1.6172fe015e13cp-20},
    {0x1.ec709dc3a03fdp+6, -0x1.ff351ff200000p+16, -0x1.c6042978605ffp-17},
    {0x1.e9e36e8598c97p+6, -0x1.ff342a5e00000p+16, -0x1.42981b3d7b0e6p-19},
    {0x1.e75cfb25e5daep+6, -0x1.ff33360e00000p+16, -0x1.54b635937946ep-18},
    {0x1.e4dd291f23b11p+6, -0x1.ff32430000000p+16, -0x1.249ba76fee235p-20},
    {0x1.e263de767da1dp+6, -0x1.ff31513000000p+16, -0x1.57f7a64ccd537p-20},
    {0x1.dff101b829d3bp+6, -0x1.ff30609c00000p+16, 0x1.bcfb80b357154p-17},
    {0x1.dd8479f4003dfp+6, -0x1.ff2f713e00000p+16, -0x1.67955698f89e3p-22},
    {0x1.db1e2eba2bfabp+6, -0x1.ff2e831600000p+16, 0x1.8a20738a4d800p-18},
    {0x1.d8be0817f5ffep+6, -0x1.ff2d961e00000p+16, -0x1.a19723a80db6ap-17},
    {0x1.d663ee94a85b9p+6, -0x1.ff2caa5600000p+16, -0x1.266189ddac908p-17},
    {0x1.d40fcb2e891bcp+6, -0x1.ff2bbfba00000p+16, 0x1.c22a3e377a525p-20},
    {0x1.d1c18757ec0f0p+6, -0x1.ff2ad64600000p+16, 0x1.94a871b636195p-19},
    {0x1.cf790cf45a967p+6, -0x1.ff29edf800000p+16, 0x1.34c4e99e1c6c6p-17},
    {0x1.cd364655d0c7ap+6, -0x1.ff2906cc00000p+16, 0x1.96a286955d67ep-19},
    {0x1.caf91e3a0f252p+6, -0x1.ff2820c000000p+16, -0x1.7c3eca28e69cap-19},
    {0x1.c8c17fc8003b3p+6, -0x1.ff273bd200000p+16, 0x1.eaa609080d4b4p-19},
    {0x1.c68f568d31760p+6, -0x1.ff2657fe00000p+16, 0x1.c8f11979a5db7p-19},
    {0x1.c4628e7b5e8b8p+6, -0x1.ff25754200000p+16, 0x1.e5a0f0a080995p-18},
    {0x1.c23b13e60edb5p+6, -0x1.ff24939a00000p+16, -0x1.589e6b6268210p-18},
    {0x1.c018d380442b9p+6, -0x1.ff23b30600000p+16, 0x1.b156c7be51680p-18},
    {0x1.bdfbba5a3a303p+6, -0x1.ff22d38000000p+16, -0x1.4d8fc561c8d44p-17},
    {0x1.bbe3b5df364f3p+6, -0x1.ff21f50a00000p+16, 0x1.feed32bbde43fp-17},
    {0x1.b9d0b3d3671a3p+6, -0x1.ff21179c00000p+16, -0x1.b2bf46fd85522p-20},
    {0x1.b7c2a251d2f9ep+6, -0x1.ff203b3800000p+16, 0x1.0c1678ae89767p-17},
    {0x1.b5b96fca558e1p+6, -0x1.ff1f5fd800000p+16, -0x1.520c7c69211fep-17},
    {0x1.b3b50affab47dp+6, -0x1.ff1e857e00000p+16, 0x1.8593d9308437ep-17},
    {0x1.b1b563058ac9dp+6, -0x1.ff1dac2200000p+16, -0x1.a7c883a5fc8afp-17},
    {0x1.afba673ecb9dbp+6, -0x1.ff1cd3c800000p+16, 0x1.da59dded9b445p-17},
    {0x1.adc4075b99d15p+6, -0x1.ff1bfc6800000p+16, 0x1.60002ccfe43f5p-18},
    {0x1.abd23357b614bp+6, -0x1.ff1b260200000p+16, -0x1.25f54d163379ap-18},
    {0x1.a9e4db78c1f20p+6, -0x1.ff1a509400000p+16, -0x1.6a9a5050809dbp-17},
    {0x1.a7fbf04c97bf9p+6, -0x1.ff197c1c00000p+16, -0x1.6278fd810b546p-17},
    {0x1.a61762a7aded9p+6, -0x1.ff18a89800000p+16, -0x1.57f7a64ccd537p-21},
    {0x1.a43723a385553p+6, -0x1.ff17d60400000p+16, -0x1.2d9f7698ce769p-17},
    {0x1.a25b249d2231bp+6, -0x1.ff17046000000p+16, -0x1.8e3cfc25f0ce6p-19},
    {0x1.a08357338f6f8p+6, -0x1.ff1633a800000p+16, -0x1.7e86f9c2154fbp-17},
    {0x1.9eafad466bffep+6, -0x1.ff1563dc00000p+16, -0x1.4ffd659064390p-19},
    {0x1.9ce018f481e2dp+6, -0x1.ff1494f800000p+16, -0x1.8ee37cd2ea9d3p-18},
    {0x1.9b148c9a669bbp+6, -0x1.ff13c6fc00000p+16, 0x1.35e6435ebd377p-17},
    {0x1.994cfad124c76p+6, -0x1.ff12f9e400000p+16, 0x1.a548045ecbc5dp-17},
    {0x1.9789566cee8d2p+6, -0x1.ff122dae00000p+16, 0x1.eaa65b49696e3p-19},
    {0x1.95c9927bd8a6ep+6, -0x1.ff11625a00000p+16, 0x1.9cf24b2077c3fp-17},
    {0x1.940da2449dbe4p+6, -0x1.ff1097e400000p+16, 0x1.cc67e6db516dep-18},
    {0x1.9255794569df3p+6, -0x1.ff0fce4a00000p+16, -0x1.dc1d1164e932bp-17},
    {0x1.90a10b32adc32p+6, -0x1.ff0f058e00000p+16, 0x1.170d02a99b4c6p-17},
    {0x1.8ef04bf5f9b89p+6, -0x1.ff0e3daa00000p+16, 0x1.748f0e3b05e4ep-17},
    {0x1.8d432facdfeebp+6, -0x1.ff0d769c00000p+16, -0x1.1ab6674e5008ep-17},
    {0x1.8b99aaa7ddec9p+6, -0x1.ff0cb06600000p+16, 0x1.06544836121bap-17},
    {0x1.89f3b1694cffep+6, -0x1.ff0beb0200000p+16, -0x1.2d9f7698ce769p-18},
    {0x1.885138a4596d5p+6, -0x1.ff0b267200000p+16, 0x1.93f98ea94bc1cp-17},
    {0x1.86b2353c0032ap+6, -0x1.ff0a62b000000p+16, -0x1.fcd15f101c142p-18},
    {0x1.85169c421328fp+6, -0x1.ff099fbe00000p+16, -0x1.bc299eb3c3bf9p-18},
    {0x1.837e62f643580p+6, -0x1.ff08dd9a00000p+16, 0x1.59ffab62f339dp-17},
    {0x1.81e97ec5314e4p+6, -0x1.ff081c4000000p+16, 0x1.043579625f7a4p-17},
    {0x1.8057e54783511p+6, -0x1.ff075bb000000p+16, 0x1.70700a00fdd55p-17},
    {0x1.7ec98c41013afp+6, -0x1.ff069be800000p+16, 0x1.e4411672b0c89p-17},
    {0x1.7d3e699fb5deep+6, -0x1.ff05dce600000p+16, 0x1.9b135395510d2p-17},
    {0x1.7bb6737b15c86p+6, -0x1.ff051ea800000p+16, -0x1.cd5dc13cad28ep-20},
    {0x1.7a31a0132b331p+6, -0x1.ff04612e00000p+16, -0x1.c98ad5f05247cp-19},
    {0x1.78afe5cfc7134p+6, -0x1.ff03a47600000p+16, 0x1.db76303b21929p-22},
    {0x1.77313b3fb70c1p+6, -0x1.ff02e87e00000p+16, 0x1.79e0caa9c9ab8p-19},
    {0x1.75b5971800307p+6, -0x1.ff022d4400000p+16, -0x1.e20a0a450bc93p-19},
    {0x1.743cf0331e6ccp+6, -0x1.ff0172c800000p+16, 0x1.177c23362928cp-18},
    {0x1.72c73d9048786p+6, -0x1.ff00b90600000p+16, -0x1.9c06a835ea6efp-17},
    {0x1.71547652b82fep+6, -0x1.ff00000000000p+16, 0.0},
};

/// The table in arrays of their own (one index for all), with the centres c themselves, indexed by
/// the top 8 bits of m: entry i is c = 1 + ⌊(i + 1)/2⌋/128, the nearest (saves the rounding of i).
struct Split {
    double centre[256], scaled_inverse[256], log_hi[256], log_lo[256];
};

constexpr Split make_split() noexcept {
    Split r{};
    for (int i = 0; i < 256; ++i) {
        const int j = (i + 1) / 2;
        r.centre[i] = 1.0 + j / 128.0;
        r.scaled_inverse[i] = table[j].scaled_inverse;
        r.log_hi[i] = table[j].log_hi;
        r.log_lo[i] = table[j].log_lo;
    }
    return r;
}

inline constexpr Split split = make_split();

} // namespace pow_detail

/// y as fast_pow takes it: rounded towards 0 to 21 bits, or NaN when |y| > 32 or y is NaN (then
/// fast_pow is std::pow). A caller with a fixed y (a Bell's 2·slope) computes it once.
inline double pow_exponent_head(double y) noexcept {
    const double head = std::bit_cast<double>(std::bit_cast<std::uint64_t>(y) & 0xffffffff00000000u);
    return std::abs(y) <= 32.0 ? head : std::numeric_limits<double>::quiet_NaN();
}

/// xʸ, given y_head = pow_exponent_head(y). For a normal x > 0, |y| ≤ 32 and |y·ln x| ≤ 707 (results
/// in about [2⁻¹⁰²⁰, 2¹⁰²⁰]):
///   x = 2ᵉ·m, m in [1, 2) rounded to c = 1 + j/128 (|m − c| ≤ 2⁻⁸, m − c exact),
///   λ = 128·log₂ x = (128·e + 128·log₂ c) + v + g(v), v = (128/ln 2)·(m − c)/c (|v| ≤ 0.722),
///   g(v) = (128/ln 2)·log1p(v·ln 2/128) − v by a degree-6 fit (error below 2⁻⁵⁵ in λ);
/// the first part is a multiple of 2⁻¹⁵ below 2¹⁷ in magnitude, so its product with y_head is exact
/// and only the small rest, |y·(v + g)| ≤ 24, is rounded. Then xʸ = 2^(yλ/128) as in fast_exp:
/// 2^(k/128) from its table times eʳ, r = (yλ − k)·ln 2/128, by Taylor to r⁵. Each of the roundings
/// of v, of the products and of the sums costs at most about 2⁻⁵³·0.73·|y| in λ, so the result is
/// within about 0.5 + 0.017·|y| ulp of the exact xʸ (≤ 1.05 ulp at |y| = 32, 0.75 measured) and
/// within 1 ulp of std::pow (tests/unit/eval/fast_pow_test.cpp). Everything else (x ≤ 0,
/// subnormal, ∞ or NaN, |y| > 32 or NaN, results near under- and overflow) takes std::pow.
inline double fast_pow(double x, double y, double y_head) noexcept {
    const std::uint64_t ix = std::bit_cast<std::uint64_t>(x);
    const std::uint64_t biased = ix >> 52; // ≥ 2048 when x < 0
    if (biased - 1u >= 0x7feu) return std::pow(x, y);
    const auto& t = pow_detail::split;
    const std::uint64_t j = (ix >> 44) & 255u; // the top 8 bits of m
    const double m = std::bit_cast<double>((ix & 0x000fffffffffffffu) | 0x3ff0000000000000u);
    const double v = (m - t.centre[j]) * t.scaled_inverse[j];
    const double hi = static_cast<double>(static_cast<std::int64_t>(biased << 7u)) + t.log_hi[j];
    constexpr double b2 = -0x1.62e42fefa39efp-9, b3 = 0x1.47fd3ffa9c4dcp-17, b4 = -0x1.55046a1402401p-25,
                     b5 = 0x1.7a3493a990949p-33, b6 = -0x1.b4eb97b375f5bp-41;
    const double g = v * v * (b2 + v * (b3 + v * (b4 + v * (b5 + v * b6))));
    const double lo = v + (g + t.log_lo[j]);
    // y·λ = y_head·hi (exact: 21 + 32 bits) + (y − y_head)·hi + y·lo; NaN when y_head is
    const double w_hi = y_head * hi;
    const double w_lo = (y - y_head) * hi + y * lo;
    const double w = w_hi + w_lo;
    if (!(std::abs(w) <= 130560.0)) return std::pow(x, y); // 1020·128
    constexpr double shift = 0x1.8p52; // adding it rounds to an integer
    const double k_shifted = w + shift;
    const std::uint64_t ki = std::bit_cast<std::uint64_t>(k_shifted); // low bits: 2⁵¹ + k
    const double f = (w_hi - (k_shifted - shift)) + w_lo;              // |f| ≤ ½: r = f·ln 2/128
    const std::uint64_t i = ki & 127u;
    const double scale = std::bit_cast<double>(exp_detail::split.bits[i] + (ki << 45));
    constexpr double a1 = 0x1.62e42fefa39efp-8, a2 = 0x1.ebfbdff82c58fp-17, a3 = 0x1.c6b08d704a0c0p-26,
                     a4 = 0x1.3b2ab6fba4e77p-35, a5 = 0x1.5d87fe78a6731p-45; // (ln 2/128)ⁿ/n!
    const double p = f * (a1 + f * (a2 + f * (a3 + f * (a4 + f * a5))));
    return scale + scale * (p + exp_detail::split.correction[i]);
}

/// xʸ: fast_pow(x, y, pow_exponent_head(y)).
inline double fast_pow(double x, double y) noexcept { return fast_pow(x, y, pow_exponent_head(y)); }

} // namespace fuzzy::eval
