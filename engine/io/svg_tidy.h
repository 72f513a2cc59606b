// What cairo 1.16's SVG backend leaves for us to do: its `surfaceN` and `imageN`
// ids count every cairo surface the process ever made, so the same figure would
// get other bytes in another document, and it ignores a pattern's nearest filter,
// so viewers would smooth the map's cells. The figure layer tidies each document
// it writes (figure.cc).
#ifndef AMLOC_ENGINE_IO_SVG_TIDY_H_
#define AMLOC_ENGINE_IO_SVG_TIDY_H_

#include <string>

namespace amloc {

// Returns `svg`, a document from cairo's SVG surface, with the `surface` and
// `image` ids (and the references to them) numbered 1, 2, … in the order they
// first appear, and every <image> drawn unsmoothed (image-rendering:
// optimizeSpeed for SVG 1.1 viewers, pixelated for CSS ones).
std::string TidySvg(const std::string& svg);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_SVG_TIDY_H_
