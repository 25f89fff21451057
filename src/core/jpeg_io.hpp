// JPEG through the system's libjpeg (libjpeg62-turbo), loaded with dlopen()
// on the first JPEG: the same library and the same default decoding
// (JDCT_ISLOW, fancy upsampling) as OpenImageIO's JPEG reader, so the same
// samples, at the start-up cost of one small library, paid only then.
#pragma once
#include <string>
#include <vector>

namespace crackkit::jpeg_io {

// 8-bit grey or YCbCr JPEGs only: false (and nothing decoded) for any other
// colour space, a libjpeg warning or error, or when libjpeg cannot be loaded;
// the caller then hands the file to OpenImageIO. Samples as floats v * (1/255),
// row 0 = top.
bool decode(const std::string& bytes, int* width, int* height, int* channels, std::vector<float>* px);

}  // namespace crackkit::jpeg_io
