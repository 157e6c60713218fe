// DOM-free image codecs: TGA and PNG in, straight RGBA8888 out, read by stb_image's rules so the
// editor shows what the game shows; the engine's sheet TGA and an RGBA PNG out.
export { ImageDecodeError, MAX_IMAGE_PIXELS, MAX_IMAGE_SIDE } from './errors.ts';
export { decodeTga, encodeTga } from './tga.ts';
export { decodePng } from './png.ts';
export { encodePng, type EncodeProgress } from './png-encode.ts';
export { decodeImage, type DecodeResult } from './decode.ts';
