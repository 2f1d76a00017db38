import { register } from 'tsx/esm/api';
register();
const { buildFabric } = await import('/work/main/src/fabric/build.ts');
const { parseSpec } = await import('/work/main/src/fabric/spec.ts');
const { jerseyCenterlines } = await import('/work/main/src/fabric/weft-knit/jersey-centerlines.ts');
const spec = parseSpec({version:1,kind:'weft-knit',wales:100,courses:100,yarns:[{id:'a',model:'tube',coreDiameter:1}]});
for (let i=0;i<4;i++){ let t=performance.now(); jerseyCenterlines(100,100,spec.loop,24); const a=performance.now()-t; t=performance.now(); const f=buildFabric(spec); console.log('centerlines',a.toFixed(1),'build',(performance.now()-t).toFixed(1), f.stats.buildMs);}
