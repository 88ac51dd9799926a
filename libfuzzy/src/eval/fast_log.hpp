// SPDX-License-Identifier: MIT
#pragma once

// ln x for the Tsukamoto Sigmoid's inverse, inline: the table method, the way fast_pow takes its
// logarithm, in natural units and with the leading products exact.

#include <bit>
#include <cmath>
#include <cstdint>

namespace fuzzy::eval {

namespace log_detail {

/// For c = 1 + j/128 (j = 0..128): 1/c as its nearest 9-bit number and the rest, and ln c as a
/// multiple of 2⁻⁴² and the rest. Computed with 200-bit arithmetic (mpmath).
struct Entry {
    double inverse_hi, inverse_lo, log_hi, log_lo;
};

inline constexpr Entry table[129] = {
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

/// The table in arrays of their own, with the centres, indexed by the top 8 bits of the
/// significand: entry i is c = 1 + ⌊(i + 1)/2⌋/128, the nearest.
struct Split {
    double centre[256], inverse_hi[256], inverse_lo[256], log_hi[256], log_lo[256];
};

constexpr Split make_split() noexcept {
    Split r{};
    for (int i = 0; i < 256; ++i) {
        const int j = (i + 1) / 2;
        r.centre[i] = 1.0 + j / 128.0;
        r.inverse_hi[i] = table[j].inverse_hi;
        r.inverse_lo[i] = table[j].inverse_lo;
        r.log_hi[i] = table[j].log_hi;
        r.log_lo[i] = table[j].log_lo;
    }
    return r;
}

inline constexpr Split split = make_split();

} // namespace log_detail

/// ln x. For a normal x > 0: x = 2ᵉ·m, m in [1, 2) rounded to c = 1 + j/128 (|m − c| ≤ 2⁻⁸, exact),
/// ln x = (e·ln2_hi + ln c_hi) + u + g(u) + (ln c_lo + e·ln2_lo), u = (m − c)/c = (m − c)·(1/c)_hi
/// + (m − c)·(1/c)_lo, whose first product is exact (9 + 44 bits), as is the first sum (multiples
/// of 2⁻⁴²); g(u) = log1p(u) − u by a degree-7 fit (within 2⁻⁶³·|u|). Near 1 (e = 0, c = 1) the
/// one rounding is the last: within 0.51 ulp; elsewhere the inner sum, at most |u| ≤ 2⁻⁸ against
/// |ln x| ≥ 2⁻⁸, rounds first: within 1.5 ulp, 0.75 measured (tests/unit/eval/fast_pow_test.cpp)
/// and 1 ulp of std::log. Zero, subnormal, negative, ∞ and NaN take std::log.
inline double fast_log(double x) noexcept {
    const std::uint64_t ix = std::bit_cast<std::uint64_t>(x);
    const std::uint64_t biased = ix >> 52; // ≥ 2048 when x < 0
    if (biased - 1u >= 0x7feu) return std::log(x);
    const auto& t = log_detail::split;
    const std::uint64_t j = (ix >> 44) & 255u; // the top 8 bits of m
    const double m = std::bit_cast<double>((ix & 0x000fffffffffffffu) | 0x3ff0000000000000u);
    const double d = m - t.centre[j];
    const double u_hi = d * t.inverse_hi[j], u_lo = d * t.inverse_lo[j];
    const double u = u_hi + u_lo;
    const double e = static_cast<double>(static_cast<std::int64_t>(biased) - 1023);
    constexpr double ln2_hi = 0x1.62e42fefa3800p-1, ln2_lo = 0x1.ef35793c76730p-45;
    const double head = e * ln2_hi + t.log_hi[j];
    constexpr double c3 = 0x1.5555555555556p-2, c4 = -0x1.ffffffff6fff6p-3, c5 = 0x1.9999999919990p-3,
                     c6 = -0x1.5556d556aef01p-3, c7 = 0x1.24939e7b21ce1p-3;
    const double g = u * u * (-0.5 + u * (c3 + u * (c4 + u * (c5 + u * (c6 + u * c7)))));
    return head + (u_hi + (u_lo + (g + (t.log_lo[j] + e * ln2_lo))));
}

} // namespace fuzzy::eval
