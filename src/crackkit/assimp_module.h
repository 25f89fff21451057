/* crackkit's Assimp importer: the C interface of src/assimp/assimp_module.cpp
   (the only code linked against Assimp) and the message its program
   crackkit-assimp-import (src/assimp/import_main.cpp) sends back to the core
   (src/core/mesh_assimp.cpp), which runs it for each mesh file in one of the
   formats Assimp reads for crackkit (FBX, COLLADA, DirectX .x, 3DS).

   The message on the program's stdout, in the machine's byte order (the
   program runs beside its caller): uint64 CRACKKIT_ASSIMP_WIRE; a status byte
   (0: a scene, 1: Assimp's refusal as a string); for a scene the material
   count, each material (name, texture, image_format, image as strings; 4
   doubles base_color; wrap_u, wrap_v as uint64), the part count, each part
   (name as a string; nvertices, ntriangles; positions, normals, uvs,
   triangles, tri_material as arrays). A count is a uint64, a string a count
   and its bytes, an array a uint64 present flag (0 for NULL) and its bytes. */
#pragma once
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* "CRKASS", then the message's version, bumped whenever it changes. */
#define CRACKKIT_ASSIMP_WIRE 0x43524b4153530003ull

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

/* Imports the file's bytes (path gives the name and the format hint). On
   failure returns CANNOT_READ with Assimp's message in err. */
int crackkit_assimp_read(const char* path, const void* bytes, size_t size, crackkit_assimp_scene* out, char* err,
                         size_t errlen);
void crackkit_assimp_free(crackkit_assimp_scene* scene);

#ifdef __cplusplus
}
#endif
