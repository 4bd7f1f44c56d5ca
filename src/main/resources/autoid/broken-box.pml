<?xml version="1.0" encoding="UTF-8"?>
<!-- A broken PML for the classroom fault "broken PML": the paper's box with its Height missing. -->
<PML>
  <ID>urn:epc:id:gid:95100000.12345.1</ID>
  <NAME>Sample box (Height missing)</NAME>
  <MSR LABEL="Length" M="1">0.10</MSR>
  <MSR LABEL="Width" M="1">0.05</MSR>
</PML>
