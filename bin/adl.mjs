#!/usr/bin/env node
// The `adl` command from the TypeScript sources, through tsx: what the tests spawn, so they run
// the code as it is now with no build step. The package's bin is the built lib/adl.mjs.
import { register } from 'tsx/esm/api';

register();
await import('../src/cli/bin.ts');
