<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's box (Figure 11) with the marker module stated explicitly (marker.md).
     ID and NAME are optional additions read by this project (docs/autoid.md). -->
<PML>
  <ID>urn:epc:id:gid:95100000.12345.1</ID>
  <NAME>Sample box (white paper, 0.10 x 0.05 x 0.05 m)</NAME>
  <MSR LABEL="Length" M="1">0.10</MSR>
  <MSR LABEL="Width" M="1">0.05</MSR>
  <MSR LABEL="Height" M="1">0.05</MSR>
  <MSR LABEL="Module" M="1">0.005</MSR>
</PML>
