// Decodes a binary DIS 7 Entity State PDU with open-dis (open-dis-javascript) and prints every
// field as "key value" lines, for dis_interop_test to compare with what Avalon encoded.
// Usage: node decode_espdu.js <node_modules dir> <pdu.bin>
'use strict';
const fs = require('fs');
const path = require('path');
const dis7 = require(path.join(process.argv[2], 'open-dis', 'dist', 'dis7.min.js'));

const buf = fs.readFileSync(process.argv[3]);
const ab = buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.length);
const pdu = new dis7.PduFactory().createPdu(ab);
if (!pdu || pdu.pduType !== 1) {
  console.error('not an Entity State PDU');
  process.exit(2);
}

const out = [];
const put = (key, value) => out.push(key + ' ' + value);
put('protocol_version', pdu.protocolVersion);
put('exercise_id', pdu.exerciseID);
put('pdu_type', pdu.pduType);
put('protocol_family', pdu.protocolFamily);
put('timestamp', pdu.timestamp);
put('length', pdu.length);
put('pdu_status', pdu.pduStatus);
put('site', pdu.entityID.siteID);
put('application', pdu.entityID.applicationID);
put('entity', pdu.entityID.entityID);
put('force_id', pdu.forceId);
put('variable_parameter_count', pdu.numberOfVariableParameters);
for (const [prefix, t] of [['type', pdu.entityType], ['alt', pdu.alternativeEntityType]]) {
  put(prefix + '.kind', t.entityKind);
  put(prefix + '.domain', t.domain);
  put(prefix + '.country', t.country);
  put(prefix + '.category', t.category);
  put(prefix + '.subcategory', t.subcategory);
  put(prefix + '.specific', t.specific);
  put(prefix + '.extra', t.extra);
}
const v3 = (prefix, v) => ['x', 'y', 'z'].forEach((c) => put(prefix + '.' + c, String(v[c])));
v3('velocity', pdu.entityLinearVelocity);
v3('location', pdu.entityLocation);
put('orientation.psi', String(pdu.entityOrientation.psi));
put('orientation.theta', String(pdu.entityOrientation.theta));
put('orientation.phi', String(pdu.entityOrientation.phi));
put('appearance', pdu.entityAppearance);
const dr = pdu.deadReckoningParameters;
put('dr.algorithm', dr.deadReckoningAlgorithm);
put('dr.parameters', dr.parameters.map((b) => (b & 255).toString(16).padStart(2, '0')).join(''));
v3('acceleration', dr.entityLinearAcceleration);
v3('angular_velocity', dr.entityAngularVelocity);
put('marking.charset', pdu.marking.characterSet);
put('marking', pdu.marking.characters.map((c) => (c & 255).toString(16).padStart(2, '0')).join(''));
put('capabilities', pdu.capabilities);
pdu.variableParameters.forEach((p, i) => {
  put('vp' + i + '.record_type', p.recordType);
  put('vp' + i + '.f64', String(p.variableParameterFields1));
  put('vp' + i + '.u32', p.variableParameterFields2);
  put('vp' + i + '.u16', p.variableParameterFields3);
  put('vp' + i + '.u8', p.variableParameterFields4);
});
console.log(out.join('\n'));
