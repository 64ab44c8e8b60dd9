/*
 * trace_constants.h — the cone trace's constants, declared once for C++ and GLSL.
 *
 * The shaders include this file (and node_layout.h) through the shader loader, which inlines the
 * object-like `#define PV_...` lines of a C header (src/gl/shader_program.cpp), so only plain
 * #define lines with literal values belong here: no types, no functions. The CPU reference ray
 * caster (reference_tracer.h) includes it as C++. docs/renderer.md explains each rule.
 */
#ifndef POLYVOX_RENDER_TRACE_CONSTANTS_H
#define POLYVOX_RENDER_TRACE_CONSTANTS_H

/* Level of detail: a node is sampled whole, not descended, once its edge (in voxels) is at most
 * PV_LOD_SCALE times the cone's footprint at the node's entry distance (pixel angle x distance). */
#define PV_LOD_SCALE 1.0f

/* Front-to-back compositing stops once the remaining transmittance falls below 1/256. */
#define PV_TRACE_MIN_TRANSMITTANCE 0.00390625f

/* The CPU reference's traversal stack: each level pops one node and pushes at most four children
 * (a ray crosses at most four octants of a cube), so 3 per level plus the root. (The shader keeps
 * at most one ancestor per level, PV_MAX_DEPTH entries: docs/renderer.md.) */
#define PV_TRACE_STACK_SIZE 62

/* Directions closer than this to an axis plane are nudged, so 1/d stays finite in both tracers. */
#define PV_TRACE_MIN_DIRECTION 1e-7f

/* Light model (world space): a hemisphere ambient (sky above, ground below, blended by n.up)
 * plus one Lambertian key light from PV_LIGHT_DIR (normalised by the code). */
#define PV_LIGHT_DIR_X 0.35f
#define PV_LIGHT_DIR_Y 0.80f
#define PV_LIGHT_DIR_Z 0.48f
#define PV_LIGHT_KEY 0.70f
#define PV_LIGHT_SKY 0.38f
#define PV_LIGHT_GROUND 0.18f

/* Node data: the GL copy of the Data Buffer is read as up to this many RGBA32UI buffer textures
 * (texture units PV_BINDING_NODES_0 ..), each no larger than GL_MAX_TEXTURE_BUFFER_SIZE texels;
 * the Head Buffer copy and the counters are SSBOs (bindings PV_BINDING_HEADS, _COUNTERS). */
#define PV_DATA_MAX_CHUNKS 4
#define PV_BINDING_NODES_0 0
#define PV_BINDING_HEADS 4
#define PV_BINDING_COUNTERS 5

/* Debug counters (PV_BINDING_COUNTERS, uint each): traced rays and the nodes they visited, and
 * the same for the rays that met material (the level of detail shows in those; rays through
 * the empty part of a box visit a few nodes at any distance). */
#define PV_COUNTER_RAYS 0
#define PV_COUNTER_VISITS 1
#define PV_COUNTER_HIT_RAYS 2
#define PV_COUNTER_HIT_VISITS 3
#define PV_COUNTER_COUNT 4

/* Output modes: the shaded image, or nodes visited per pixel as a grey level (1/64 per node). */
#define PV_OUTPUT_SHADED 0
#define PV_OUTPUT_VISITS 1

#endif /* POLYVOX_RENDER_TRACE_CONSTANTS_H */
