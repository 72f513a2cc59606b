// The colour scale of belief and decision pictures: a perceptual ramp whose CIE
// L* lightness falls evenly from a pale yellow (low) through orange and magenta
// to a deep violet (high), so equal steps of the value read as equal steps of
// colour, also in greyscale print.
#ifndef AMLOC_ENGINE_IO_COLORMAP_H_
#define AMLOC_ENGINE_IO_COLORMAP_H_

#include "engine/io/png_image.h"

namespace amloc {

// Returns the colour of `t` in [0, 1] (clamped): 0 pale, 1 dark.
Rgb RampColor(double t);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_COLORMAP_H_
