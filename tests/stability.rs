//! Stability where lighting and rasterization methods fail (issue 7): each case
//! drives the library through its C entry points, renders into a guarded client
//! buffer (guard bytes before and after, checked after every frame) and asserts
//! something that fails if the behaviour breaks: exact or bounded pixel values,
//! GL error codes, state queried back after an invalid call, memory growth.
//!
//! Run: `cargo test --release --test stability`. Cases where Mesa defines the
//! behaviour also have a C program `c-tests/edge_*.c` that the conformance test
//! compares with Mesa (`GL_LITE_CONFORMANCE_FILTER=edge_`).
//!
//! Behaviour chosen, and why (Mesa 22.3 where it defines it; else the spec; else documented):
//!
//! | case | behaviour | source | test |
//! |---|---|---|---|
//! | zero-length normal, no GL_NORMALIZE | N.L = 0: emission + ambient terms only | Mesa, spec arithmetic | `zero_normal_without_normalize_*` |
//! | zero-length normal, GL_NORMALIZE / GL_RESCALE_NORMAL | stays zero (no NaN): emission + ambient only | Mesa | `zero_normal_with_*`, `sphere_with_some_zero_normals_*` |
//! | sphere-map texture coordinates of an unlit batch right after a lit one of as many vertices | from its own normals (the pipeline had kept the lit batch's transformed normals and used them) | spec 2.10.4 | `sphere_map_of_an_unlit_batch_*` |
//! | positional light exactly at a vertex | VP = 0: no diffuse/specular, ambient scaled by attenuation with d = 0 | Mesa (without a linear term; with one Mesa computes d = 0 * inf = NaN and stores white: documented departure) | `light_exactly_at_a_vertex_*` |
//! | spotlight exactly at a vertex | VP = 0 is outside every cone: nothing, not even its ambient | Mesa | `spotlight_exactly_at_a_vertex_*` |
//! | all attenuation constants zero | 1/0 kept finite (f32::MAX): lit terms saturate, terms whose colour is 0 stay 0 | documented: Mesa computes 0 * inf = NaN and stores 255 (white) there, which is garbage | `all_attenuation_constants_zero_*`, `zero_constant_attenuation_*` |
//! | shininess 0 with N.H = 0 | 0^0 = 1: full specular | Mesa, IEEE pow | `shininess_zero_with_n_dot_h_zero_*` |
//! | shininess 128 | 0^128 = 0; finite highlight peaking where N = H | spec | `shininess_128_*` |
//! | spot cutoff 0 | the cone test is strict (cos > cos cutoff): nothing, even on the axis | Mesa | `spot_cutoff_0_*` |
//! | spot cutoff 90 | whole half space; vertices exactly on the 90 degree cone get nothing | Mesa | `spot_cutoff_90_*` |
//! | spot cutoff 180 | not a spotlight: direction and exponent unused | spec | `spot_cutoff_180_*` |
//! | spot exponent 128 | cos^128, finite, between unlit and unspotted | spec | `spot_exponent_128_*` |
//! | zero spot direction | normalizes to zero: cos = 0, outside any cone <= 90; unused at 180 | Mesa | `zero_spot_direction_*` |
//! | out-of-range cutoff/exponent/shininess/attenuation, NaN | GL_INVALID_VALUE, value kept | spec 2.14.2 | `out_of_range_spot_*` |
//! | directional light of zero direction | VP = 0: ambient only (a spot then excludes everything) | Mesa | `directional_*_zero_direction_*` |
//! | grazing light, light turned by 1e-6 degrees | no pixel changes by more than 1 level (the spec's specular switch at N.L = 0 adds at most (N.H)^s; shininess 20 keeps that under half a level) | spec | `grazing_light_does_not_flicker_*` |
//! | modelview scale(0, 0, 0) | geometry collapses: no pixels, no error | spec | `zero_scale_modelview_*` |
//! | singular modelview (scale(1, 1, 0)) | normal matrix = identity | Mesa | `flattening_modelview_*` |
//! | singular modelview up to rounding (R * scale(1, 1, 0) * R^-1, f32 det ~1e-8) | normal matrix = identity: singular when \|det\| <= 2^-20 times the product of the row lengths (scale-aware; src/core/matrix.rs `is_singular`) | documented: Mesa inverts the rounding noise (probed: normals far from unit length even under GL_NORMALIZE, a lit sphere turns dark) | `rotated_flattening_modelview_*`, lib `rounded_singular_matrix_is_singular` |
//! | tiny but well-conditioned modelview (scale(1e-3), scale(1e-3, 2e-3, 1e-3)) | inverted exactly: normals grow by 1/scale (not the singular fallback) | spec 2.11.3 | `tiny_but_well_conditioned_*`, lib `tiny_but_well_conditioned_scales_invert` |
//! | vertex with w near 0 (+-1e-30, denormal) | a point at infinity: clipped homogeneously, exact region | spec 2.12, Mesa | `vertex_with_w_near_zero_*` |
//! | colour towards a vertex with w near 0 | perspective-correct to within a level, as in Mesa (fixed in src/raster/triangle.rs: where the vertices' 1/w differ by more than 16x, attributes interpolate through barycentric weights instead of f32 planes, which were up to 27 levels off) | Mesa | `colour_towards_a_vertex_with_w_near_zero_*` |
//! | per-fragment lighting (`GL_LITE_LIGHTING=perpixel`) | the highlight Gouraud misses, to 1 level of the hand value; agrees with per-vertex lighting on a 128x128 sphere (max 6, mean < 0.15 levels), with constant normals (1 level, also two-sided, colour material, separate specular, texture, fog); flat shading, lines and points unchanged; zero normals, opposite normals, light at a fragment, w near 0: valid colours | documented (src/raster/shade.rs) | `perpixel::*` |
//! | vertex (0, 0, 0, 0) | no point: its primitives draw nothing | Mesa | `vertex_with_all_coordinates_zero_*` |
//! | all w < 0 | outside the view volume | spec 2.12, Mesa | `triangle_with_all_w_negative_*` |
//! | behind the eye | cut at the near plane, as the same quad cut by hand | spec, Mesa | `geometry_behind_the_eye_*` |
//! | one vertex at 1e30 | clipped to the viewport, exact region | Mesa | `vertex_at_1e30_*` |
//! | every vertex near 1e30 / f32::MAX | valid colours only, deterministic (f32 clipping cannot place such edges exactly; Mesa's coverage is off too) | documented | `triangle_with_every_vertex_near_1e30_*` |
//! | outlined (GL_LINE) triangle with vertices near +-1e24 | finishes at once, valid colours: clipped vertices are put exactly on the plane they were clipped against (fixed in src/core/clip.rs: they used to land ~1e17 outside, and the line loops, then over the whole bounding box, ran for hours; src/raster/line.rs now visits only the clip rectangle) | documented | `outlined_triangle_with_vertices_near_1e24_*` |
//! | NaN / Inf in any vertex component | the primitives using that vertex are dropped, nothing else changes | Mesa | `nan_and_inf_vertices_*`, `nan_vertex_in_a_strip_*` |
//! | NaN colour / NaN or Inf normal | colour component 0; N.L not > 0: ambient only | documented: Mesa stores a NaN colour as 0 or 1 depending on where it was set, and lights a NaN normal as ambient-only or white depending on the component; an infinite normal without GL_NORMALIZE Mesa saturates (N.L = inf), gl_lite's normal transform turns it into NaN (ambient only) | `nan_colour_and_normal_*` |
//! | slivers | a fan of 2000 slivers covers its rectangle exactly (no holes, no spill); slivers below the 1/256 subpixel grid cover at most one row | llvmpipe rules | `fan_of_slivers_*`, `sliver_thinner_*` |
//! | zero-area triangles, quads, polygons | no pixels | spec 3.5.1, Mesa | `zero_area_triangles_*` |
//! | ten million vertices in one glBegin/glEnd | no crash, correct image; drawn in chunks of 8192 vertices carrying what the primitive type shares (src/core/batch.rs): peak RSS grows by about 2 MB (bound 64 MB; 2.7 GB before chunking); chunked and one-piece renders byte-identical for all ten primitive types with flat shading, two-sided lighting, glMaterial inside, edge flags, stipple (lib `chunk_tests`) | issue 7 | `ten_million_vertices_*` |
//! | display lists: name 0, bad mode, nesting, glEndList alone, negative counts and ranges, bad types, NULL names, self-calling lists | GL_INVALID_VALUE / ENUM / OPERATION, nothing changed; recursion stops at GL_MAX_LIST_NESTING | spec 5.4 | `display_list_*`, C `edge_lists_arrays` |
//! | glGenLists / glDeleteLists over huge ranges | constant time and memory, also for 2^31 - 1 (names are kept as ranges) | documented | `gen_lists_with_a_huge_range_*`, `gen_and_delete_lists_over_*` |
//! | vertex arrays: bad sizes, strides, types, modes, counts, NULL indices, NULL enabled array, inside glBegin | GL_INVALID_VALUE / ENUM / OPERATION, nothing drawn or changed; valid arrays draw like immediate mode | spec 2.8, project rule | `vertex_array*`, `client_attrib_stack_*`, C `edge_lists_arrays` (not negative strides: Mesa 22.3 crashes on the next draw) |
//! | 1x1 buffer, 1x1 viewport | only that pixel | spec | `one_by_one_*` |
//! | maximum viewport (16384 = GL_MAX_VIEWPORT_DIMS) | exact colour ramp over a 16384-pixel row; larger sizes clamp; a buffer over 16384 is refused | spec, OSMesa | `maximum_viewport_*`, `oversized_viewport_*` |
//! | viewport origin at +-2^31 | nothing drawn, no overflow | documented | `viewport_far_outside_*` |
//! | glBitmap / glReadPixels at positions or sizes near the ends of the int range | exactly the part inside the window drawn or read, no overflow in debug or release (spans clipped in i64: src/core/rasterpos.rs `visible_span`); a glReadPixels image larger than the address space (pack row length, skips or size near i32::MAX): GL_INVALID_VALUE, nothing written | documented | `bitmap_far_outside_*`, `bitmap_at_the_ends_*`, `read_pixels_near_the_end_*`, `read_pixels_at_extreme_*`, `read_pixels_whose_image_*`, lib `visible_span_*`, `pack_layout_*` |
//! | glTexImage / glTexSubImage whose unpack layout overflows or runs past the end of memory, or a sub-image region outside the texture | GL_INVALID_VALUE before any client byte is read (checked layout: src/core/texture/format.rs `client_layout`; region checked first when executed immediately, as Mesa does) | spec + Mesa | `texture_uploads_never_read_*`, lib `impossible_client_layouts_*` |
//! | OSMESA_ROW_LENGTH below the width | rows overlap as Mesa writes them | Mesa | `osmesa_row_length_below_the_width_*` |
//! | RGBA client buffer in the default layout (Y_UP 1, rows `width` apart) | it is the colour buffer, drawn into directly: a pixel the client writes is read back; after OSMESA_Y_UP 0 / another row length the image is copied out at glFlush/glFinish, and back in the default layout it is the buffer's again; unbinding (or binding another buffer) waits for the drawing, and the old buffer is never read or written again (the client may free it); a buffer of another layout (BGRA, ...) is filled at glFinish and a rebound one gets the image | OSMesa (Mesa's documentation: the colour buffer is the client's memory; Mesa 22.3 for the other layouts) | `an_rgba_client_buffer_is_the_colour_buffer_*`, `a_buffer_of_another_layout_*` |
//! | matrix stack overflow / underflow | GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW, depth and top unchanged (32/32/10) | spec, Mesa | `matrix_stack_*`, `drawing_after_an_overflow_*` |
//! | NULL pointer arguments | GL_INVALID_VALUE, nothing read or written; OSMesa calls return GL_FALSE | project rule | `null_pointers_*` |
//! | invalid enums | GL_INVALID_ENUM, state unchanged, nothing written (also glLightf/glMaterialf with a vector pname, where Mesa raises nothing, and glReadPixels with a bad format, where Mesa raises GL_INVALID_OPERATION) | spec 2.5 | `invalid_enums_*`, `only_the_first_error_*` |
//! | commands between glBegin and glEnd | GL_INVALID_OPERATION, state unchanged, the primitive still drawn; attributes and glMaterial allowed | spec 2.6.3, Mesa | `commands_not_allowed_*`, `attributes_and_material_*`, `end_without_begin_*` |
//! | `fork` while the queue thread draws a bin of the context's triangles | the child goes on rendering in the context and gets the parent's image: a `pthread_atfork` handler waits until the queue is idle and holds new jobs back through the fork (src/ffi/fork.rs, src/raster/pool.rs); without it the child waited forever for the parent's thread | project rule | `fork::a_child_forked_*` |
//! | gl* with no current context | nothing happens, nothing written, glGetError 0 | Mesa, documented | `calls_without_a_current_context_*`, `destroying_the_current_context_*` |
//! | two contexts in two threads | each image identical to the scene rendered alone | thread-local current context | `two_contexts_in_two_threads_*`, C `edge_two_threads` |
//! | same scene twice | identical bytes (same and fresh context) | determinism | `the_same_scene_rendered_twice_*` |
//! | 1, 2, 3 or 7 rasterizer threads | identical bytes (lit, blended, textured, tiny, scissored, stippled, fill+lines) | every pixel drawn by one band worker in primitive order | `every_scene_gives_the_same_bytes_on_1_2_3_and_7_threads` |
//!
//! Fuzzing (`fuzz/`, `tests/fuzz_replay.rs`) drives the same entry points with
//! arbitrary calls and checks guard bytes, panics and error codes after each.

#[path = "stability/api.rs"]
mod api;
#[path = "stability/bands.rs"]
mod bands;
#[path = "stability/current_slot.rs"]
mod current_slot;
#[path = "stability/fork.rs"]
mod fork;
#[path = "stability/geometry.rs"]
mod geometry;
#[path = "stability/lighting.rs"]
mod lighting;
#[path = "stability/lists_arrays.rs"]
mod lists_arrays;
#[path = "stability/memory.rs"]
mod memory;
#[path = "stability/perpixel.rs"]
mod perpixel;
#[path = "stability/scene.rs"]
mod scene;
#[path = "stability/target.rs"]
mod target;
#[path = "stability/threads.rs"]
mod threads;
