// Expected entropy of reading one beam (paper eqs. 4–6), three ways (docs/model.md §1):
// `exhaustive`, the literal double sum over cells and readings (the reference);
// `exact`, the identity E[H] = H(Bel) − I(D; S) over the histogram of belief mass
// per expected-range bin; `gaussian`, the paper's §3.4 mixture approximation.
#ifndef AMLOC_ENGINE_ENTROPY_EXPECTED_ENTROPY_H_
#define AMLOC_ENGINE_ENTROPY_EXPECTED_ENTROPY_H_

#include <string>
#include <vector>

#include "engine/common/enum_names.h"
#include "engine/common/status.h"
#include "engine/sensor/beam_model.h"

namespace amloc {

enum class EntropyMethod { kExhaustive, kExact, kGaussian };

// The names of each EntropyMethod, as options and outputs spell them.
inline constexpr EnumName<EntropyMethod> kEntropyMethodNames[] = {
    {EntropyMethod::kExhaustive, "exhaustive"},
    {EntropyMethod::kExact, "exact"},
    {EntropyMethod::kGaussian, "gaussian"}};

// Returns the method's name.
std::string EntropyMethodName(EntropyMethod method);

// Returns I(D; S) = H(Σ_d M[·][d] A_d) − Σ_d A_d H(M[·][d]) for the belief mass A_d
// per expected-range bin (A sums to 1) and the likelihood table M, in nats.
double MutualInformation(const std::vector<double>& mass_per_bin,
                         const LikelihoodTable& likelihood);

}  // namespace amloc

#endif  // AMLOC_ENGINE_ENTROPY_EXPECTED_ENTROPY_H_
