// The export layer: bytes out and in. The image codecs (TGA and PNG, read by stb_image's rules)
// and animations composed frame by frame into GIF and APNG at the game's timing.
export * from './codecs/index.ts';
export * from './animation.ts';
