/* The C interface between crackkit's core (src/core/image.cpp) and its
   OpenImageIO module (src/imageio/oiio_module.cpp, libcrackkit_oiio.so),
   which the core loads with dlopen() only when an image needs it. */
#pragma once
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped whenever a struct or a signature below changes. */
#define CRACKKIT_OIIO_ABI 1

enum { CRACKKIT_OIIO_OK = 0, CRACKKIT_OIIO_CANNOT_OPEN = 1, CRACKKIT_OIIO_CANNOT_DECODE = 2 };

typedef struct crackkit_oiio_image {
  int width, height, nchannels;
  int alpha_channel; /* -1: none named by the file */
  float* pixels;     /* width*height*nchannels, row 0 = top; NULL when smaller than 2x2 */
} crackkit_oiio_image;

int crackkit_oiio_abi(void);
/* Decodes subimage 0, mip 0 of the file's bytes (path gives the name and the
   format hint) to float. On failure returns CANNOT_OPEN or CANNOT_DECODE with
   OpenImageIO's message in err (width/height are set for CANNOT_DECODE). */
int crackkit_oiio_read(const char* path, const void* bytes, size_t size, crackkit_oiio_image* out, char* err,
                       size_t errlen);
void crackkit_oiio_free(float* pixels);
/* ImageBufAlgo::resize with a box filter of one float channel. */
int crackkit_oiio_resize_box(const float* src, int width, int height, float* dst, int dst_width, int dst_height);

#ifdef __cplusplus
}
#endif
