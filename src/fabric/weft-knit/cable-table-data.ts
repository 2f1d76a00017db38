/**
 * The cross tables' data, installed on import (cable-tables.ts says who imports it and why it
 * is apart). Written by scripts/relax-cable-offsets.ts.
 */
import lone from './cable-offsets.json';
import lattice from './cable-lattice-offsets.json';
import rope from './cable-rope-offsets.json';
import { installCableTables } from './cable-tables';

installCableTables({ lone, rope, lattice });
