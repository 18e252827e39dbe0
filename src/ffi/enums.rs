//! The `GLenum` values this layer decodes (OpenGL 1.5 and Mesa's headers).
#![allow(missing_docs)]

// Errors and strings
pub const GL_NO_ERROR: u32 = 0;
pub const GL_VENDOR: u32 = 0x1F00;
pub const GL_RENDERER: u32 = 0x1F01;
pub const GL_VERSION: u32 = 0x1F02;
pub const GL_EXTENSIONS: u32 = 0x1F03;

// Faces and orientation
pub const GL_FRONT: u32 = 0x0404;
pub const GL_BACK: u32 = 0x0405;
pub const GL_FRONT_AND_BACK: u32 = 0x0408;
pub const GL_CW: u32 = 0x0900;
pub const GL_CCW: u32 = 0x0901;
pub const GL_FLAT: u32 = 0x1D00;
pub const GL_SMOOTH: u32 = 0x1D01;

// Capabilities
pub const GL_POINT_SMOOTH: u32 = 0x0B10;
pub const GL_LINE_SMOOTH: u32 = 0x0B20;
pub const GL_LINE_STIPPLE: u32 = 0x0B24;
pub const GL_POLYGON_SMOOTH: u32 = 0x0B41;
pub const GL_POLYGON_STIPPLE: u32 = 0x0B42;
pub const GL_CULL_FACE: u32 = 0x0B44;
pub const GL_LIGHTING: u32 = 0x0B50;
pub const GL_COLOR_MATERIAL: u32 = 0x0B57;
pub const GL_FOG: u32 = 0x0B60;
pub const GL_DEPTH_TEST: u32 = 0x0B71;
pub const GL_STENCIL_TEST: u32 = 0x0B90;
pub const GL_NORMALIZE: u32 = 0x0BA1;
pub const GL_ALPHA_TEST: u32 = 0x0BC0;
pub const GL_DITHER: u32 = 0x0BD0;
pub const GL_BLEND: u32 = 0x0BE2;
pub const GL_INDEX_LOGIC_OP: u32 = 0x0BF1;
pub const GL_COLOR_LOGIC_OP: u32 = 0x0BF2;
pub const GL_SCISSOR_TEST: u32 = 0x0C11;
pub const GL_TEXTURE_GEN_S: u32 = 0x0C60;
pub const GL_TEXTURE_GEN_Q: u32 = 0x0C63;
pub const GL_AUTO_NORMAL: u32 = 0x0D80;
pub const GL_MAP1_COLOR_4: u32 = 0x0D90;
pub const GL_MAP1_VERTEX_4: u32 = 0x0D98;
pub const GL_MAP2_COLOR_4: u32 = 0x0DB0;
pub const GL_MAP2_VERTEX_4: u32 = 0x0DB8;
pub const GL_TEXTURE_1D: u32 = 0x0DE0;
pub const GL_TEXTURE_2D: u32 = 0x0DE1;
pub const GL_POLYGON_OFFSET_POINT: u32 = 0x2A01;
pub const GL_POLYGON_OFFSET_LINE: u32 = 0x2A02;
pub const GL_POLYGON_OFFSET_FILL: u32 = 0x8037;
pub const GL_RESCALE_NORMAL: u32 = 0x803A;
pub const GL_TEXTURE_3D: u32 = 0x806F;
pub const GL_MULTISAMPLE: u32 = 0x809D;
pub const GL_CLIP_PLANE0: u32 = 0x3000;
pub const GL_LIGHT0: u32 = 0x4000;

// Lights and materials
pub const GL_AMBIENT: u32 = 0x1200;
pub const GL_DIFFUSE: u32 = 0x1201;
pub const GL_SPECULAR: u32 = 0x1202;
pub const GL_POSITION: u32 = 0x1203;
pub const GL_SPOT_DIRECTION: u32 = 0x1204;
pub const GL_SPOT_EXPONENT: u32 = 0x1205;
pub const GL_SPOT_CUTOFF: u32 = 0x1206;
pub const GL_CONSTANT_ATTENUATION: u32 = 0x1207;
pub const GL_LINEAR_ATTENUATION: u32 = 0x1208;
pub const GL_QUADRATIC_ATTENUATION: u32 = 0x1209;
pub const GL_EMISSION: u32 = 0x1600;
pub const GL_SHININESS: u32 = 0x1601;
pub const GL_AMBIENT_AND_DIFFUSE: u32 = 0x1602;
pub const GL_COLOR_INDEXES: u32 = 0x1603;
pub const GL_LIGHT_MODEL_LOCAL_VIEWER: u32 = 0x0B51;
pub const GL_LIGHT_MODEL_TWO_SIDE: u32 = 0x0B52;
pub const GL_LIGHT_MODEL_AMBIENT: u32 = 0x0B53;
pub const GL_SHADE_MODEL: u32 = 0x0B54;
pub const GL_COLOR_MATERIAL_FACE: u32 = 0x0B55;
pub const GL_COLOR_MATERIAL_PARAMETER: u32 = 0x0B56;
pub const GL_LIGHT_MODEL_COLOR_CONTROL: u32 = 0x81F8;
pub const GL_SINGLE_COLOR: u32 = 0x81F9;
pub const GL_SEPARATE_SPECULAR_COLOR: u32 = 0x81FA;

// Matrices
pub const GL_MODELVIEW: u32 = 0x1700;
pub const GL_PROJECTION: u32 = 0x1701;
pub const GL_TEXTURE: u32 = 0x1702;
pub const GL_MATRIX_MODE: u32 = 0x0BA0;
pub const GL_MODELVIEW_STACK_DEPTH: u32 = 0x0BA3;
pub const GL_PROJECTION_STACK_DEPTH: u32 = 0x0BA4;
pub const GL_TEXTURE_STACK_DEPTH: u32 = 0x0BA5;
pub const GL_MODELVIEW_MATRIX: u32 = 0x0BA6;
pub const GL_PROJECTION_MATRIX: u32 = 0x0BA7;
pub const GL_TEXTURE_MATRIX: u32 = 0x0BA8;
pub const GL_MAX_MODELVIEW_STACK_DEPTH: u32 = 0x0D36;
pub const GL_MAX_PROJECTION_STACK_DEPTH: u32 = 0x0D38;
pub const GL_MAX_TEXTURE_STACK_DEPTH: u32 = 0x0D39;

// Queries
pub const GL_CURRENT_COLOR: u32 = 0x0B00;
pub const GL_CURRENT_NORMAL: u32 = 0x0B02;
pub const GL_CURRENT_TEXTURE_COORDS: u32 = 0x0B03;
pub const GL_POINT_SIZE: u32 = 0x0B11;
pub const GL_POINT_SIZE_RANGE: u32 = 0x0B12;
pub const GL_POINT_SIZE_GRANULARITY: u32 = 0x0B13;
pub const GL_LINE_WIDTH: u32 = 0x0B21;
pub const GL_LINE_WIDTH_RANGE: u32 = 0x0B22;
pub const GL_LINE_WIDTH_GRANULARITY: u32 = 0x0B23;
pub const GL_POLYGON_MODE: u32 = 0x0B40;
pub const GL_EDGE_FLAG: u32 = 0x0B43;
pub const GL_CULL_FACE_MODE: u32 = 0x0B45;
pub const GL_FRONT_FACE: u32 = 0x0B46;
pub const GL_DEPTH_RANGE: u32 = 0x0B70;
pub const GL_DEPTH_WRITEMASK: u32 = 0x0B72;
pub const GL_DEPTH_CLEAR_VALUE: u32 = 0x0B73;
pub const GL_DEPTH_FUNC: u32 = 0x0B74;
pub const GL_VIEWPORT: u32 = 0x0BA2;
pub const GL_COLOR_CLEAR_VALUE: u32 = 0x0C22;
pub const GL_COLOR_WRITEMASK: u32 = 0x0C23;
pub const GL_INDEX_MODE: u32 = 0x0C30;
pub const GL_RGBA_MODE: u32 = 0x0C31;
pub const GL_DOUBLEBUFFER: u32 = 0x0C32;
pub const GL_STEREO: u32 = 0x0C33;
pub const GL_PERSPECTIVE_CORRECTION_HINT: u32 = 0x0C50;
pub const GL_POINT_SMOOTH_HINT: u32 = 0x0C51;
pub const GL_LINE_SMOOTH_HINT: u32 = 0x0C52;
pub const GL_POLYGON_SMOOTH_HINT: u32 = 0x0C53;
pub const GL_FOG_HINT: u32 = 0x0C54;
pub const GL_GENERATE_MIPMAP_HINT: u32 = 0x8192;
pub const GL_UNPACK_ROW_LENGTH: u32 = 0x0CF2;
pub const GL_UNPACK_SKIP_ROWS: u32 = 0x0CF3;
pub const GL_UNPACK_SKIP_PIXELS: u32 = 0x0CF4;
pub const GL_UNPACK_ALIGNMENT: u32 = 0x0CF5;
pub const GL_PACK_SWAP_BYTES: u32 = 0x0D00;
pub const GL_PACK_LSB_FIRST: u32 = 0x0D01;
pub const GL_PACK_ROW_LENGTH: u32 = 0x0D02;
pub const GL_PACK_SKIP_ROWS: u32 = 0x0D03;
pub const GL_PACK_SKIP_PIXELS: u32 = 0x0D04;
pub const GL_PACK_ALIGNMENT: u32 = 0x0D05;
pub const GL_UNPACK_SWAP_BYTES: u32 = 0x0CF0;
pub const GL_UNPACK_LSB_FIRST: u32 = 0x0CF1;
pub const GL_MAX_LIGHTS: u32 = 0x0D31;
pub const GL_MAX_CLIP_PLANES: u32 = 0x0D32;
pub const GL_MAX_TEXTURE_SIZE: u32 = 0x0D33;
pub const GL_MAX_VIEWPORT_DIMS: u32 = 0x0D3A;
pub const GL_SUBPIXEL_BITS: u32 = 0x0D50;
pub const GL_RED_BITS: u32 = 0x0D52;
pub const GL_GREEN_BITS: u32 = 0x0D53;
pub const GL_BLUE_BITS: u32 = 0x0D54;
pub const GL_ALPHA_BITS: u32 = 0x0D55;
pub const GL_DEPTH_BITS: u32 = 0x0D56;
pub const GL_STENCIL_BITS: u32 = 0x0D57;
pub const GL_ACCUM_RED_BITS: u32 = 0x0D58;
pub const GL_ACCUM_GREEN_BITS: u32 = 0x0D59;
pub const GL_ACCUM_BLUE_BITS: u32 = 0x0D5A;
pub const GL_ACCUM_ALPHA_BITS: u32 = 0x0D5B;
pub const GL_INDEX_BITS: u32 = 0x0D51;
pub const GL_ALIASED_POINT_SIZE_RANGE: u32 = 0x846D;
pub const GL_ALIASED_LINE_WIDTH_RANGE: u32 = 0x846E;
pub const GL_MAX_ELEMENTS_VERTICES: u32 = 0x80E8;
pub const GL_MAX_ELEMENTS_INDICES: u32 = 0x80E9;

// Hint modes
pub const GL_DONT_CARE: u32 = 0x1100;
pub const GL_FASTEST: u32 = 0x1101;
pub const GL_NICEST: u32 = 0x1102;

// Clear bits
pub const GL_DEPTH_BUFFER_BIT: u32 = 0x0000_0100;
pub const GL_ACCUM_BUFFER_BIT: u32 = 0x0000_0200;
pub const GL_STENCIL_BUFFER_BIT: u32 = 0x0000_0400;
pub const GL_COLOR_BUFFER_BIT: u32 = 0x0000_4000;

// Pixel formats and types
pub const GL_BYTE: u32 = 0x1400;
pub const GL_UNSIGNED_BYTE: u32 = 0x1401;
pub const GL_SHORT: u32 = 0x1402;
pub const GL_UNSIGNED_SHORT: u32 = 0x1403;
pub const GL_INT: u32 = 0x1404;
pub const GL_UNSIGNED_INT: u32 = 0x1405;
pub const GL_FLOAT: u32 = 0x1406;
pub const GL_DOUBLE: u32 = 0x140A;
pub const GL_UNSIGNED_SHORT_5_6_5: u32 = 0x8363;
pub const GL_DEPTH_COMPONENT: u32 = 0x1902;
pub const GL_RED: u32 = 0x1903;
pub const GL_GREEN: u32 = 0x1904;
pub const GL_BLUE: u32 = 0x1905;
pub const GL_ALPHA: u32 = 0x1906;
pub const GL_RGB: u32 = 0x1907;
pub const GL_RGBA: u32 = 0x1908;
pub const GL_LUMINANCE: u32 = 0x1909;
pub const GL_LUMINANCE_ALPHA: u32 = 0x190A;
pub const GL_BGR: u32 = 0x80E0;
pub const GL_BGRA: u32 = 0x80E1;
