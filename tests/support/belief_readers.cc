#include "tests/support/belief_readers.h"

namespace amloc::test {

std::vector<double> ReadThenScan(ComputeBackend& backend, int reader, const ReaderInputs& in) {
  std::vector<double> out;
  switch (reader) {
    case 0:
      out.push_back(backend.Entropy());
      break;
    case 1:
      out.push_back(backend.TotalMass());
      break;
    case 2:
      out.push_back(backend.Normalize());
      break;
    case 3: {
      const std::size_t peak = backend.ArgMax();
      out.push_back(backend.GetBelief().data()[peak]);
      break;
    }
    case 4:
      out.push_back(backend.ApplyBeams(in.beams).mass_kept);
      break;
    case 5:
      out.push_back(backend.MixUniform(0.1));
      break;
    case 6:
      for (const auto& h : backend.RangeHistograms(*in.table, in.offsets, in.num_bins)) {
        out.insert(out.end(), h.begin(), h.end());
      }
      break;
    case 7:
      out.push_back(backend.ExhaustiveExpectedEntropy(*in.table, in.exhaustive_offset,
                                                      in.likelihood, in.num_bins));
      break;
    case 8:
      out.push_back(backend.ApplyMotion(in.motion).mass_kept);
      break;
  }
  out.push_back(backend.ApplyBeams(in.beams).mass_kept);
  out.push_back(backend.Entropy());
  return out;
}

}  // namespace amloc::test
