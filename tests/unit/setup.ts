// Builds in the unit tests run as in a Node entry: the cross tables installed at once (src/fabric/weft-knit/cable-tables.ts).
import '../../src/fabric/weft-knit/cable-table-data';
