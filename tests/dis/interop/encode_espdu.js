// Encodes a DIS 7 Entity State PDU with open-dis from "key value" lines (the keys printed by
// decode_espdu.js) and writes its bytes, for dis_interop_test to decode with Avalon.
// Usage: node encode_espdu.js <node_modules dir> <fields.txt> <out.bin>
'use strict';
const fs = require('fs');
const path = require('path');
const dis7 = require(path.join(process.argv[2], 'open-dis', 'dist', 'dis7.min.js'));

const f = {};
for (const line of fs.readFileSync(process.argv[3], 'utf8').split('\n')) {
  const space = line.indexOf(' ');
  if (space > 0) f[line.slice(0, space)] = line.slice(space + 1);
}
const num = (key) => {
  if (!(key in f)) throw new Error('missing field ' + key);
  return Number(f[key]);
};
const bytes = (key) => f[key].match(/../g).map((h) => parseInt(h, 16));

const e = new dis7.EntityStatePdu();
e.protocolVersion = num('protocol_version');
e.exerciseID = num('exercise_id');
e.timestamp = num('timestamp');
e.pduStatus = num('pdu_status');
e.entityID.siteID = num('site');
e.entityID.applicationID = num('application');
e.entityID.entityID = num('entity');
e.forceId = num('force_id');
for (const [prefix, t] of [['type', e.entityType], ['alt', e.alternativeEntityType]]) {
  t.entityKind = num(prefix + '.kind');
  t.domain = num(prefix + '.domain');
  t.country = num(prefix + '.country');
  t.category = num(prefix + '.category');
  t.subcategory = num(prefix + '.subcategory');
  t.specific = num(prefix + '.specific');
  t.extra = num(prefix + '.extra');
}
const v3 = (prefix, v) => ['x', 'y', 'z'].forEach((c) => { v[c] = num(prefix + '.' + c); });
v3('velocity', e.entityLinearVelocity);
v3('location', e.entityLocation);
e.entityOrientation.psi = num('orientation.psi');
e.entityOrientation.theta = num('orientation.theta');
e.entityOrientation.phi = num('orientation.phi');
e.entityAppearance = num('appearance');
const dr = e.deadReckoningParameters;
dr.deadReckoningAlgorithm = num('dr.algorithm');
dr.parameters = bytes('dr.parameters');
v3('acceleration', dr.entityLinearAcceleration);
v3('angular_velocity', dr.entityAngularVelocity);
e.marking.characterSet = num('marking.charset');
e.marking.characters = bytes('marking');
e.capabilities = num('capabilities');
const count = num('variable_parameter_count');
e.numberOfVariableParameters = count;
for (let i = 0; i < count; ++i) {
  const p = new dis7.VariableParameter();
  p.recordType = num('vp' + i + '.record_type');
  p.variableParameterFields1 = num('vp' + i + '.f64');
  p.variableParameterFields2 = num('vp' + i + '.u32');
  p.variableParameterFields3 = num('vp' + i + '.u16');
  p.variableParameterFields4 = num('vp' + i + '.u8');
  e.variableParameters.push(p);
}
e.length = 144 + 16 * count;  // open-dis does not compute it
const out = new dis7.OutputStream(new ArrayBuffer(e.length));
e.encodeToBinary(out);
fs.writeFileSync(process.argv[4], Buffer.from(out.toByteArray()));
