/* The C interface between crackkit's core (src/core/mesh_assimp.cpp) and its
   Assimp module (src/assimp/assimp_module.cpp, libcrackkit_assimp.so), which
   the core loads with dlopen() only when a mesh file has one of the formats
   Assimp reads for crackkit (FBX, COLLADA, DirectX .x, 3DS). */
#pragma once
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped whenever a struct or a signature below changes. */
#define CRACKKIT_ASSIMP_ABI 2

enum { CRACKKIT_ASSIMP_OK = 0, CRACKKIT_ASSIMP_CANNOT_READ = 1 };
/* A texture's wrap, as crackkit::UvWrap orders it. */
enum { CRACKKIT_ASSIMP_REPEAT = 0, CRACKKIT_ASSIMP_MIRRORED_REPEAT = 1, CRACKKIT_ASSIMP_CLAMP = 2 };

typedef struct crackkit_assimp_material {
  const char* name;     /* "" for Assimp's own default material (the file has none) */
  double base_color[4]; /* as the file gives it, alpha = opacity */
  const char* texture;  /* base colour (else diffuse) texture path as the file gives it ("*N": embedded, or the
                           name the file gives the embedded image), "" if none */
  int wrap_u, wrap_v;
  /* The texture's image when the file embeds it (FBX Content, "*N"): the
     encoded file's bytes and Assimp's format hint ("png", "jpg", ...);
     image_size 0 when not embedded or embedded as raw texels (not kept). */
  const unsigned char* image;
  size_t image_size;
  const char* image_format;
} crackkit_assimp_material;

/* One scene node that holds meshes: its meshes' triangles, the node's world
   transform applied (normals by the inverse-transpose, winding flipped under
   a mirroring transform). Assimp's axes and UVs (v up, as OpenGL). */
typedef struct crackkit_assimp_part {
  const char* name;
  size_t nvertices;
  const double* positions; /* 3 * nvertices */
  const double* normals;   /* 3 * nvertices, NULL unless every mesh of the node has normals */
  const double* uvs;       /* 2 * nvertices, NULL unless some mesh has UV channel 0 (others get 0,0) */
  size_t ntriangles;
  const uint32_t* triangles; /* 3 * ntriangles */
  const int* tri_material;   /* ntriangles, indexes the scene's materials */
} crackkit_assimp_part;

typedef struct crackkit_assimp_scene {
  size_t nparts;
  const crackkit_assimp_part* parts;
  size_t nmaterials;
  const crackkit_assimp_material* materials;
  void* owner; /* the module's storage behind every pointer above */
} crackkit_assimp_scene;

int crackkit_assimp_abi(void);
/* Imports the file's bytes (path gives the name and the format hint). On
   failure returns CANNOT_READ with Assimp's message in err. */
int crackkit_assimp_read(const char* path, const void* bytes, size_t size, crackkit_assimp_scene* out, char* err,
                         size_t errlen);
void crackkit_assimp_free(crackkit_assimp_scene* scene);

#ifdef __cplusplus
}
#endif
