export { ImageDecodeError, MAX_IMAGE_PIXELS, MAX_IMAGE_SIDE } from './errors.ts';
export { decodeTga, encodeTga } from './tga.ts';
export { decodePng } from './png.ts';
export { encodePng } from './png-encode.ts';
export { decodeImage, type DecodeResult } from './decode.ts';
