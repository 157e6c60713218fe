// An animation as the game plays it: its frames composed by the one compositor, at the game's timing.
import { encodeApng, type ApngOptions } from './apng.ts';
import { composeFrame, type ComposeOptions, type PartImages } from '../render/compose.ts';
import { encodeGif, type GifOptions } from './gif.ts';
import type { RgbaImage } from '../render/image.ts';
import { frameNumbers, frameSeconds } from '../render/layout.ts';
import type { AdlModel } from '../model/model.ts';
import type { EncodeProgress } from './codecs/png-encode.ts';

export { apngDelay, encodeApng, type ApngOptions } from './apng.ts';
export { encodeGif, gifDelays, type GifOptions } from './gif.ts';

export interface AnimationFrames {
  /** Frames 1..frameCount, each frameWidth × frameHeight. */
  frames: RgbaImage[];
  /** How long the game holds each: max(DELAY, 1/16) s. */
  delaysSec: number[];
}

export type AnimationExport = ({ ok: true } & AnimationFrames) | { ok: false; error: string };

/** Composes every frame of an animation, with how long the game shows each, or why it cannot. */
export function exportAnimation(model: AdlModel, animation: string, images: PartImages, options: ComposeOptions = {}): AnimationExport {
  const anim = model.animations.get(animation);
  if (!anim) return { ok: false, error: `there is no animation named ${animation}` };
  if (anim.frameCount < 1) return { ok: false, error: `${animation} has no frames` };
  if (model.frameWidth <= 0 || model.frameHeight <= 0) return { ok: false, error: 'the frame size is unknown (CONFIG SIZE is missing or invalid)' };
  if (!anim.skeleton || !model.skeletons.has(anim.skeleton)) return { ok: false, error: `${animation} has no usable SKELETON` };
  if (anim.frames.size < anim.frameCount) return { ok: false, error: `${animation} has missing frames (the game would refuse this file)` };
  const frames: RgbaImage[] = [];
  for (const n of frameNumbers(anim)) {
    const frame = composeFrame(model, { kind: 'animation', animation, frame: n }, images, options);
    if (!frame) return { ok: false, error: `frame ${n} of ${animation} cannot be built` };
    frames.push(frame);
  }
  const hold = frameSeconds(anim.delay);
  return { ok: true, frames, delaysSec: frames.map(() => hold) };
}

export type AnimationFormat = 'gif' | 'apng';

/** The animation as GIF or APNG bytes, ready to download, or why it cannot be made. */
export function encodeAnimation(
  model: AdlModel, animation: string, images: PartImages, format: AnimationFormat,
  options: ComposeOptions & GifOptions & ApngOptions = {}, progress?: EncodeProgress,
): { ok: true; bytes: Uint8Array } | { ok: false; error: string } {
  const result = exportAnimation(model, animation, images, options);
  if (!result.ok) return result;
  const loop = options.loop ?? true;
  const bytes = format === 'gif'
    ? encodeGif(result.frames, result.delaysSec, { loop }, progress)
    : encodeApng(result.frames, result.delaysSec, { loop }, progress);
  return { ok: true, bytes };
}
