// Every property test runs the same cases on every machine: one seed for all of them (a test may
// still name its own) and a fixed number of runs, never cut short by a time limit.
import fc from 'fast-check';

fc.configureGlobal({ seed: 20, numRuns: 100 });
