<?xml version="1.0" encoding="UTF-8"?>
<!-- The sample box as a PML Core 1.0 document (docs/autoid.md, "Reading PML Core"):
     the object is the Tag whose Data/XML carries MSR measurements; its pmluid:ID is the EPC.
     The Sensor's own ID identifies the reader and is not the box's. -->
<pmlcore:Sensor xmlns:pmlcore="urn:autoid:specification:interchange:PMLCore:xml:schema:1"
                xmlns:pmluid="urn:autoid:specification:universal:Identifier:xml:schema:1">
  <pmluid:ID>urn:epc:id:gid:95100000.1.7</pmluid:ID>
  <pmlcore:Observation>
    <pmlcore:DateTime>2003-09-15T10:00:00Z</pmlcore:DateTime>
    <pmlcore:Tag>
      <pmluid:ID>urn:epc:id:gid:95100000.12345.1</pmluid:ID>
      <pmlcore:Data>
        <pmlcore:XML>
          <NAME>Sample box (white paper, 0.10 x 0.05 x 0.05 m)</NAME>
          <MSR LABEL="Length" M="1">0.10</MSR>
          <MSR LABEL="Width" M="1">0.05</MSR>
          <MSR LABEL="Height" M="1">0.05</MSR>
          <MSR LABEL="Module" M="1">0.005</MSR>
        </pmlcore:XML>
      </pmlcore:Data>
    </pmlcore:Tag>
  </pmlcore:Observation>
</pmlcore:Sensor>
