// SPDX-License-Identifier: MIT
#pragma once

// ln x for the Tsukamoto Sigmoid's inverse, inline: the table method. The reduction and the table
// serve fast_pow too (eval/fast_pow.hpp), whose logarithm is in units of ln 2 / 128.

#include <bit>
#include <cmath>
#include <cstdint>

namespace fuzzy::eval {

namespace log_detail {

/// For c = 1 + j/128 (j = 0..128): 1/c as its nearest 9-bit number and the rest, and ln c as a
/// multiple of 2⁻⁴² and the rest. Computed with 200-bit arithmetic (mpmath).
struct Natural {
    double inverse_hi, inverse_lo, log_hi, log_lo;
};

inline constexpr Natural natural[129] = {
    {0x1.0000000000000p+0, 0.0, 0.0, 0.0},
    {0x1.fc00000000000p-1, 0x1.fc07f01fc07f0p-15, 0x1.fe02a6b100000p-8, 0x1.9e23f0dda40e4p-46},
    {0x1.f800000000000p-1, 0x1.f81f81f81f820p-13, 0x1.fc0a8b0fc0000p-7, 0x1.f1e7cf6d3a69cp-50},
    {0x1.f400000000000p-1, 0x1.196792909c560p-11, 0x1.7b91b07d60000p-6, -0x1.3b955b602ace4p-44},
    {0x1.f000000000000p-1, 0x1.f07c1f07c1f08p-11, 0x1.f829b0e780000p-6, 0x1.980267c7e09e4p-45},
    {0x1.ed00000000000p-1, -0x1.fc267f099fc26p-12, 0x1.39e87b9fe8000p-5, 0x1.eafd480ad9015p-44},
    {0x1.e900000000000p-1, 0x1.31abf0b7672a0p-13, 0x1.77458f6330000p-5, -0x1.181dce586af09p-44},
    {0x1.e500000000000p-1, 0x1.ceb240795ceb2p-11, 0x1.b42dd71198000p-5, -0x1.c827ae5d6704cp-46},
    {0x1.e200000000000p-1, -0x1.e1e1e1e1e1e1ep-13, 0x1.f0a30c0118000p-5, -0x1.d599e83368e91p-45},
    {0x1.de00000000000p-1, 0x1.75b8fe21a291cp-11, 0x1.16536eea38000p-4, -0x1.47c5e768fa309p-46},
    {0x1.db00000000000p-1, -0x1.9f89467e251a0p-13, 0x1.341d7961bc000p-4, 0x1.1d09299837610p-44},
    {0x1.d700000000000p-1, 0x1.ed952e0b0ce46p-11, 0x1.51b073f060000p-4, 0x1.83f69278e686ap-44},
    {0x1.d400000000000p-1, 0x1.d41d41d41d41dp-13, 0x1.6f0d28ae58000p-4, -0x1.4b4641b664613p-44},
    {0x1.d100000000000p-1, -0x1.a538489fc5e69p-12, 0x1.8c345d6318000p-4, 0x1.b20f5acb42a66p-44},
    {0x1.ce00000000000p-1, -0x1.ea5dbf193d4bbp-11, 0x1.a926d3a4ac000p-4, 0x1.563650bd22a9cp-44},
    {0x1.ca00000000000p-1, 0x1.2cc157b864407p-11, 0x1.c5e548f5bc000p-4, 0x1.d0c57585fbe06p-46},
    {0x1.c700000000000p-1, 0x1.c71c71c71c71cp-13, 0x1.e27076e2b0000p-4, -0x1.a342c2af0003cp-45},
    {0x1.c400000000000p-1, -0x1.c3f8f01c3f8f0p-15, 0x1.fec9131dc0000p-4, -0x1.54555d1ae6607p-44},
    {0x1.c100000000000p-1, -0x1.f8fc7e3f1f8fcp-13, 0x1.0d77e7cd08000p-3, 0x1.cb2cd2ee2f482p-44},
    {0x1.be00000000000p-1, -0x1.6a3b35fc845a9p-12, 0x1.1b72ad52f6000p-3, 0x1.e80a41811a396p-45},
    {0x1.bb00000000000p-1, -0x1.83759f2298376p-12, 0x1.29552f8200000p-3, -0x1.5b967f4471dfcp-44},
    {0x1.b800000000000p-1, -0x1.49e112e63a6a8p-12, 0x1.371fc201e8000p-3, 0x1.ee8779b2d8abcp-44},
    {0x1.b500000000000p-1, -0x1.7e4b17e4b17e5p-13, 0x1.44d2b6ccb8000p-3, -0x1.70cc16135783cp-46},
    {0x1.b200000000000p-1, 0x1.b2036406c80d9p-16, 0x1.526e5e3a1c000p-3, -0x1.790ba37fc5238p-44},
    {0x1.af00000000000p-1, 0x1.435e50d79435ep-12, 0x1.5ff3070a7a000p-3, -0x1.8586f183bebf2p-44},
    {0x1.ac00000000000p-1, 0x1.5c06b15c06b16p-11, 0x1.6d60fe719e000p-3, -0x1.bc6e557134767p-44},
    {0x1.aa00000000000p-1, -0x1.c427e567109f9p-11, 0x1.7ab890210e000p-3, -0x1.bdb9072534a58p-45},
    {0x1.a700000000000p-1, -0x1.7f2c97f2c97f3p-12, 0x1.87fa06520c000p-3, 0x1.22120401202fcp-44},
    {0x1.a400000000000p-1, 0x1.a41a41a41a41ap-13, 0x1.9525a9cf46000p-3, -0x1.297137d9f158fp-44},
    {0x1.a100000000000p-1, 0x1.b4fe5e92c0686p-11, 0x1.a23bc1fe2c000p-3, -0x1.539cd91dc9f0bp-44},
    {0x1.9f00000000000p-1, -0x1.b8b577e613717p-12, 0x1.af3c94e80c000p-3, -0x1.a4e633fcd9066p-52},
    {0x1.9c00000000000p-1, 0x1.68a7725080ce1p-12, 0x1.bc286742d8000p-3, 0x1.9ac53f39d121cp-44},
    {0x1.9a00000000000p-1, -0x1.999999999999ap-11, 0x1.c8ff7c79aa000p-3, -0x1.7794f689f8434p-45},
    {0x1.9700000000000p-1, 0x1.c9f01970e4f81p-14, 0x1.d5c216b4fc000p-3, -0x1.1ba91bbca681bp-45},
    {0x1.9500000000000p-1, -0x1.d3c0ca4587e6bp-11, 0x1.e27076e2b0000p-3, -0x1.a342c2af0003cp-44},
    {0x1.9200000000000p-1, 0x1.f693a1c451ab3p-14, 0x1.ef0adcbdc6000p-3, -0x1.b26b79c86af24p-45},
    {0x1.9000000000000p-1, -0x1.8f9c18f9c18fap-11, 0x1.fb9186d5e4000p-3, -0x1.d572aab993c87p-47},
    {0x1.8d00000000000p-1, 0x1.80c6980c6980cp-12, 0x1.0402594b4d000p-2, 0x1.036b89ef42d7fp-48},
    {0x1.8b00000000000p-1, -0x1.a3784a062b2e4p-12, 0x1.0a324e2739000p-2, 0x1.c6bee7ef4030ep-47},
    {0x1.8800000000000p-1, 0x1.b97c2aec12653p-11, 0x1.1058bf9ae5000p-2, -0x1.4ab9d817d52cdp-44},
    {0x1.8600000000000p-1, 0x1.8618618618618p-13, 0x1.1675cababa000p-2, 0x1.8380e731f55c4p-44},
    {0x1.8400000000000p-1, -0x1.b442a6a0916b9p-12, 0x1.1c898c169a000p-2, -0x1.81410e5c62affp-44},
    {0x1.8200000000000p-1, -0x1.f9f9f9f9f9fa0p-11, 0x1.22941fbcf8000p-2, -0x1.a6976f5eb0963p-44},
    {0x1.7f00000000000p-1, 0x1.017f405fd017fp-11, 0x1.2895a13de8000p-2, 0x1.a8d7ad24c13f0p-44},
    {0x1.7d00000000000p-1, 0x1.7d05f417d05f4p-15, 0x1.2e8e2bae12000p-2, -0x1.67b1e99b72bd8p-45},
    {0x1.7b00000000000p-1, -0x1.6efb8f899e55dp-12, 0x1.347dd9a988000p-2, -0x1.5594dd4c58092p-45},
    {0x1.7900000000000p-1, -0x1.6cdfa1d6cdfa2p-11, 0x1.3a64c55694000p-2, 0x1.7a71cbcd735d0p-44},
    {0x1.7600000000000p-1, 0x1.f7390d2a6c406p-11, 0x1.404308686a000p-2, 0x1.f8ef43049f7d3p-44},
    {0x1.7400000000000p-1, 0x1.745d1745d1746p-11, 0x1.4618bc21c6000p-2, -0x1.3d82f484c84ccp-46},
    {0x1.7200000000000p-1, 0x1.0a1fd1b7af017p-11, 0x1.4be5f95778000p-2, -0x1.d7c92cd9ad824p-44},
    {0x1.7000000000000p-1, 0x1.702e05c0b8170p-12, 0x1.51aad872e0000p-2, -0x1.f4bd8db0a7cc1p-44},
    {0x1.6e00000000000p-1, 0x1.f76b4337c6cb1p-13, 0x1.5767717456000p-2, -0x1.64ead9524d7cap-44},
    {0x1.6c00000000000p-1, 0x1.6c16c16c16c17p-13, 0x1.5d1bdbf581000p-2, -0x1.8d6bdc9c7c238p-44},
    {0x1.6a00000000000p-1, 0x1.3cd153729043ep-13, 0x1.62c82f2b9c000p-2, 0x1.e54bdbd7c8a98p-44},
    {0x1.6800000000000p-1, 0x1.6816816816817p-13, 0x1.686c81e9b1000p-2, 0x1.2bb110af84054p-44},
    {0x1.6600000000000p-1, 0x1.ec6a5122f9016p-13, 0x1.6e08eaa2ba000p-2, 0x1.e38c139318d71p-46},
    {0x1.6400000000000p-1, 0x1.642c8590b2164p-12, 0x1.739d7f6bbd000p-2, 0x1.a7389314feb50p-52},
    {0x1.6200000000000p-1, 0x1.fd3b80b11fd3cp-12, 0x1.792a55fdd4000p-2, 0x1.e89f057691feap-44},
    {0x1.6000000000000p-1, 0x1.6058160581606p-11, 0x1.7eaf83b82b000p-2, -0x1.e4da62d0c25adp-49},
    {0x1.5e00000000000p-1, 0x1.d6ee340579d6fp-11, 0x1.842d1da1e9000p-2, -0x1.3a2db13ae687cp-44},
    {0x1.5d00000000000p-1, -0x1.9df51b3bea367p-11, 0x1.89a3386c14000p-2, 0x1.2d5ad38c40882p-45},
    {0x1.5b00000000000p-1, -0x1.fd4a7f529fd4ap-12, 0x1.8f11e87366000p-2, 0x1.63bf0bb4eab4cp-45},
    {0x1.5900000000000p-1, -0x1.2dcf7ea712dcfp-13, 0x1.947941c211000p-2, 0x1.beae9337451f4p-44},
    {0x1.5700000000000p-1, 0x1.ed3c506b39a23p-13, 0x1.99d958117e000p-2, 0x1.1597525dd88f0p-47},
    {0x1.5500000000000p-1, 0x1.5555555555555p-11, 0x1.9f323ecbfa000p-2, -0x1.ed03525ca2643p-44},
    {0x1.5400000000000p-1, -0x1.bdadc2fc054e4p-11, 0x1.a484090e5c000p-2, -0x1.3d7500d6523c5p-44},
    {0x1.5200000000000p-1, -0x1.7c0a8e83f5718p-12, 0x1.a9cec9a9a1000p-2, -0x1.ed9cadec02b43p-44},
    {0x1.5000000000000p-1, 0x1.5015015015015p-13, 0x1.af12932478000p-2, -0x1.e53bb31eed7a9p-44},
    {0x1.4e00000000000p-1, 0x1.7829cbc14e5e1p-11, 0x1.b44f77bcc9000p-2, -0x1.3ae68224aa2cep-47},
    {0x1.4d00000000000p-1, -0x1.51de36942462cp-11, 0x1.b985896931000p-2, 0x1.f6b31f629f11ep-47},
    {0x1.4b00000000000p-1, -0x1.4afd6a052bf5bp-16, 0x1.beb4d9da72000p-2, -0x1.21021e78b2151p-44},
    {0x1.4900000000000p-1, 0x1.4e78ecb419ba9p-11, 0x1.c3dd7a7cdb000p-2, -0x1.5946261f5a42bp-45},
    {0x1.4800000000000p-1, -0x1.47ae147ae147bp-11, 0x1.c8ff7c79aa000p-2, -0x1.7794f689f8434p-44},
    {0x1.4600000000000p-1, 0x1.978feb9f34381p-14, 0x1.ce1af0b85f000p-2, 0x1.f5bdbe95e5568p-45},
    {0x1.4400000000000p-1, 0x1.be1958b67ebb9p-11, 0x1.d32fe7e00f000p-2, -0x1.0aa7884dcd050p-44},
    {0x1.4300000000000p-1, -0x1.4ced15703c883p-12, 0x1.d83e7258a3000p-2, -0x1.835f5d48ba26dp-47},
    {0x1.4100000000000p-1, 0x1.0505050505050p-11, 0x1.dd46a04c1c000p-2, 0x1.282fb989a9274p-44},
    {0x1.4000000000000p-1, -0x1.3fb013fb013fbp-11, 0x1.e24881a7c7000p-2, -0x1.ecf1a1385d356p-45},
    {0x1.3e00000000000p-1, 0x1.165e7254813e2p-12, 0x1.e744261d68000p-2, 0x1.e1f8df68dbcf3p-44},
    {0x1.3d00000000000p-1, -0x1.9a96e115062f0p-11, 0x1.ec399d2469000p-2, -0x1.9ff45188d6065p-45},
    {0x1.3b00000000000p-1, 0x1.3b13b13b13b14p-13, 0x1.f128f5faf0000p-2, 0x1.bb2cd720ec44cp-44},
    {0x1.3a00000000000p-1, -0x1.b8f4f9e027324p-11, 0x1.f6123fa703000p-2, -0x1.d4e7aea4f0d25p-44},
    {0x1.3800000000000p-1, 0x1.3813813813814p-13, 0x1.faf588f78f000p-2, 0x1.8f6cd7d9f2754p-45},
    {0x1.3700000000000p-1, -0x1.9c83087e2e1abp-11, 0x1.ffd2e0857f000p-2, 0x1.261565f40d932p-44},
    {0x1.3500000000000p-1, 0x1.0e7d95bc609a9p-12, 0x1.02552a5a5d000p-1, 0x1.fd8d38d2bafddp-46},
    {0x1.3400000000000p-1, -0x1.46e92a10d387dp-11, 0x1.04bdf9da92800p-1, -0x1.2d9a033eff74ep-45},
    {0x1.3200000000000p-1, 0x1.f1a515885fb37p-12, 0x1.0723e5c1ce000p-1, -0x1.7f6350d38edddp-46},
    {0x1.3100000000000p-1, -0x1.737f679737f68p-12, 0x1.0986f4f573800p-1, -0x1.6fa37012b5806p-44},
    {0x1.2f00000000000p-1, 0x1.a12f684bda12fp-11, 0x1.0be72e4252800p-1, 0x1.415b4c4bdd99fp-44},
    {0x1.2e00000000000p-1, 0x1.2e025c04b8097p-16, 0x1.0e44985d1d000p-1, -0x1.ba048a8d10b4bp-44},
    {0x1.2d00000000000p-1, -0x1.812c9fb4d812dp-11, 0x1.109f39e2d5000p-1, -0x1.b4810e09b27a4p-44},
    {0x1.2b00000000000p-1, 0x1.012b404ad012bp-11, 0x1.12f719593f000p-1, -0x1.0eb3fb7398e0cp-47},
    {0x1.2a00000000000p-1, -0x1.bed61bed61bedp-13, 0x1.154c3d2f4d800p-1, -0x1.0b2b38662e34dp-44},
    {0x1.2900000000000p-1, -0x1.d3fb5dd3fb5ddp-11, 0x1.179eabbd89800p-1, 0x1.a0bfc60e6fa08p-45},
    {0x1.2700000000000p-1, 0x1.a85c40939a85cp-12, 0x1.19ee6b467c800p-1, 0x1.6ecc5cbdd7782p-45},
    {0x1.2600000000000p-1, -0x1.dd8f7f6d0eec8p-13, 0x1.1c3b81f714000p-1, -0x1.eda1b58389902p-44},
    {0x1.2500000000000p-1, -0x1.b6db6db6db6dbp-11, 0x1.1e85f5e704000p-1, 0x1.a07bd8b34be7cp-46},
    {0x1.2300000000000p-1, 0x1.159e26af37c05p-11, 0x1.20cdcd192a800p-1, 0x1.b6c9a81e87baep-44},
    {0x1.2200000000000p-1, -0x1.21fb78121fb78p-15, 0x1.23130d7bec000p-1, -0x1.7afa4392f1ba7p-46},
    {0x1.2100000000000p-1, -0x1.2e3ce60fc9de3p-11, 0x1.2555bce98f800p-1, -0x1.a61fde292977ep-48},
    {0x1.1f00000000000p-1, 0x1.c11f7047dc11fp-11, 0x1.2795e1289b000p-1, 0x1.1aeb783f3db97p-45},
    {0x1.1e00000000000p-1, 0x1.779d9fdc3a219p-12, 0x1.29d37fec2b000p-1, 0x1.1590b9ad974bap-46},
    {0x1.1d00000000000p-1, -0x1.f2a4bafdc61f3p-14, 0x1.2c0e9ed449000p-1, -0x1.74468563ce45dp-45},
    {0x1.1c00000000000p-1, -0x1.2d6fee44b5bfcp-11, 0x1.2e47436e40000p-1, 0x1.34202a10c3491p-44},
    {0x1.1a00000000000p-1, 0x1.ee58469ee5847p-11, 0x1.307d7334f1000p-1, 0x1.7c3f6b2143eadp-46},
    {0x1.1900000000000p-1, 0x1.14e02328a7012p-11, 0x1.32b1339122000p-1, -0x1.4766fd54a4c27p-44},
    {0x1.1800000000000p-1, 0x1.1811811811812p-13, 0x1.34e289d9ce000p-1, 0x1.d316eb92d885dp-45},
    {0x1.1700000000000p-1, -0x1.f976bd8c8714bp-13, 0x1.37117b5474800p-1, -0x1.28e88bf6deec9p-47},
    {0x1.1600000000000p-1, -0x1.386822b63cbefp-11, 0x1.393e0d3562800p-1, 0x1.0cd4e221301b7p-44},
    {0x1.1500000000000p-1, -0x1.e83c7d4cb125dp-11, 0x1.3b6844a000000p-1, -0x1.eea838909f3d3p-44},
    {0x1.1300000000000p-1, 0x1.72044d72044d7p-11, 0x1.3d9026a715800p-1, -0x1.055bfbd9c2f53p-45},
    {0x1.1200000000000p-1, 0x1.ac73ae9819b50p-12, 0x1.3fb5b84d17000p-1, -0x1.7b4962c55f46bp-46},
    {0x1.1100000000000p-1, 0x1.1111111111111p-13, 0x1.41d8fe8467000p-1, 0x1.5732325e617a3p-44},
    {0x1.1000000000000p-1, -0x1.0fef010fef011p-13, 0x1.43f9fe2f9d000p-1, -0x1.98858d84649f1p-45},
    {0x1.0f00000000000p-1, -0x1.854a0cb1b810fp-12, 0x1.4618bc21c6000p-1, -0x1.3d82f484c84ccp-45},
    {0x1.0e00000000000p-1, -0x1.37d5dc2e5a99dp-11, 0x1.48353d1ea8800p-1, 0x1.bee7abd176604p-46},
    {0x1.0d00000000000p-1, -0x1.a3ac10c9714fcp-11, 0x1.4a4f85db04000p-1, -0x1.44fdd840b8591p-45},
    {0x1.0b00000000000p-1, 0x1.f9bb096771e4dp-11, 0x1.4c679afccf000p-1, -0x1.c64e971322ce8p-45},
    {0x1.0a00000000000p-1, 0x1.a0429a0429a04p-11, 0x1.4e7d811b75800p-1, 0x1.d84e584c2b22cp-44},
    {0x1.0900000000000p-1, 0x1.4fce404254fcep-11, 0x1.50913cc016800p-1, 0x1.ad2f2ce96c2d6p-47},
    {0x1.0800000000000p-1, 0x1.0842108421084p-11, 0x1.52a2d265bc800p-1, -0x1.2a88c41ba8752p-44},
    {0x1.0700000000000p-1, 0x1.930523fbe3368p-12, 0x1.54b2467999800p-1, -0x1.b42b755eba5e1p-44},
    {0x1.0600000000000p-1, 0x1.26e978d4fdf3bp-12, 0x1.56bf9d5b3f000p-1, 0x1.cca08e310b9b2p-44},
    {0x1.0500000000000p-1, 0x1.97f7d73404146p-13, 0x1.58cadb5cd7800p-1, 0x1.893092f25d931p-45},
    {0x1.0400000000000p-1, 0x1.0410410410410p-13, 0x1.5ad404c35a000p-1, -0x1.a609acaab41fcp-46},
    {0x1.0300000000000p-1, 0x1.236a3ebc349dep-14, 0x1.5cdb1dc6c1800p-1, -0x1.36e612387451fp-46},
    {0x1.0200000000000p-1, 0x1.0204081020408p-15, 0x1.5ee02a9241800p-1, -0x1.8a8f29f6a02dcp-45},
    {0x1.0100000000000p-1, 0x1.0101010101010p-17, 0x1.60e32f4478800p-1, 0x1.b194f912b416ap-46},
    {0x1.0000000000000p-1, 0.0, 0x1.62e42fefa3800p-1, 0x1.ef35793c76730p-45},
};

/// For the same c: (128 / ln 2) / c rounded to double, and 128·log₂ c split into a multiple of
/// 2⁻¹⁵ less 128·1023 (the exponent's bias, so that adding 128·(biased exponent) gives 128·log₂ of
/// 2ᵉ·c exactly) and the rest. Computed with 200-bit arithmetic (mpmath).
struct Scaled {
    double inverse, log_hi, log_lo;
};

inline constexpr Scaled scaled[129] = {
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

/// Both tables in arrays of their own, with the centres, indexed by the top 8 bits of the
/// significand: entry i is c = 1 + ⌊(i + 1)/2⌋/128, the nearest (saves rounding the index).
struct Split {
    double centre[256];
    double inverse_hi[256], inverse_lo[256], log_hi[256], log_lo[256]; // natural
    double scaled_inverse[256], scaled_log_hi[256], scaled_log_lo[256]; // units of ln 2 / 128
};

constexpr Split make_split() noexcept {
    Split r{};
    for (int i = 0; i < 256; ++i) {
        const int j = (i + 1) / 2;
        r.centre[i] = 1.0 + j / 128.0;
        r.inverse_hi[i] = natural[j].inverse_hi;
        r.inverse_lo[i] = natural[j].inverse_lo;
        r.log_hi[i] = natural[j].log_hi;
        r.log_lo[i] = natural[j].log_lo;
        r.scaled_inverse[i] = scaled[j].inverse;
        r.scaled_log_hi[i] = scaled[j].log_hi;
        r.scaled_log_lo[i] = scaled[j].log_lo;
    }
    return r;
}

inline constexpr Split split = make_split();

/// x = 2^(biased − 1023)·m, m in [1, 2), and the table index of the centre nearest m (the top 8
/// bits of m); `normal` is false for zero, subnormal, negative, infinite and NaN x.
struct Reduced {
    std::uint64_t biased, index;
    double m;
    bool normal;
};

inline Reduced reduce(double x) noexcept {
    const std::uint64_t ix = std::bit_cast<std::uint64_t>(x);
    const std::uint64_t biased = ix >> 52; // ≥ 2048 when x < 0
    return {biased, (ix >> 44) & 255u, std::bit_cast<double>((ix & 0x000fffffffffffffu) | 0x3ff0000000000000u),
            biased - 1u < 0x7feu};
}

} // namespace log_detail

/// ln x. For a normal x > 0: x = 2ᵉ·m, m in [1, 2) rounded to c = 1 + j/128 (|m − c| ≤ 2⁻⁸, exact),
/// ln x = (e·ln2_hi + ln c_hi) + u + g(u) + (ln c_lo + e·ln2_lo), u = (m − c)/c = (m − c)·(1/c)_hi
/// + (m − c)·(1/c)_lo, whose first product is exact (9 + 44 bits), as is the first sum (multiples
/// of 2⁻⁴²); g(u) = log1p(u) − u by a degree-7 fit (within 2⁻⁶³·|u|). Near 1 (e = 0, c = 1) the
/// one rounding is the last: within 0.51 ulp; elsewhere the inner sum, at most |u| ≤ 2⁻⁸ against
/// |ln x| ≥ 2⁻⁸, rounds first: within 1.5 ulp, 0.75 measured (tests/unit/eval/fast_pow_test.cpp)
/// and 1 ulp of std::log. Zero, subnormal, negative, ∞ and NaN take std::log.
inline double fast_log(double x) noexcept {
    const log_detail::Reduced r = log_detail::reduce(x);
    if (!r.normal) return std::log(x);
    const auto& t = log_detail::split;
    const std::uint64_t j = r.index;
    const double d = r.m - t.centre[j];
    const double u_hi = d * t.inverse_hi[j], u_lo = d * t.inverse_lo[j];
    const double u = u_hi + u_lo;
    const double e = static_cast<double>(static_cast<std::int64_t>(r.biased) - 1023);
    constexpr double ln2_hi = 0x1.62e42fefa3800p-1, ln2_lo = 0x1.ef35793c76730p-45;
    const double head = e * ln2_hi + t.log_hi[j];
    constexpr double c3 = 0x1.5555555555556p-2, c4 = -0x1.ffffffff6fff6p-3, c5 = 0x1.9999999919990p-3,
                     c6 = -0x1.5556d556aef01p-3, c7 = 0x1.24939e7b21ce1p-3;
    const double g = u * u * (-0.5 + u * (c3 + u * (c4 + u * (c5 + u * (c6 + u * c7)))));
    return head + (u_hi + (u_lo + (g + (t.log_lo[j] + e * ln2_lo))));
}

} // namespace fuzzy::eval
