// The model's writable form, for the loader that builds it (model.ts has the read-only face that
// everything else sees; a draft is assignable to it). Not exported from the core.
import type { AdlModel, Animation, Frame, KeyedEntry, Part, Skeleton } from './model.ts';

type Writable<T> = { -readonly [K in keyof T]: T[K] };

/** An animation while the loader reads its frames. */
export interface AnimationDraft extends Writable<Omit<Animation, 'frames'>> {
  frames: Map<number, Frame>;
}

/** The model while the loader builds it; an AdlModel once returned. */
export interface ModelDraft extends Writable<Omit<AdlModel, 'parts' | 'partByName' | 'skeletons' | 'animations' | 'table'>> {
  parts: Part[];
  partByName: Map<string, Part>;
  skeletons: Map<string, Skeleton>;
  animations: Map<string, AnimationDraft>;
  table: Map<string, KeyedEntry>;
}
