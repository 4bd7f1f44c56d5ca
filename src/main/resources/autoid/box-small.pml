<?xml version="1.0" encoding="UTF-8"?>
<!-- A second product for several-box demos (issue 13): narrower than it is tall, marker module 4 mm. -->
<PML>
  <ID>urn:epc:id:gid:95100000.12346.1</ID>
  <NAME>Small box (0.08 x 0.04 x 0.05 m)</NAME>
  <MSR LABEL="Length" M="1">0.08</MSR>
  <MSR LABEL="Width" M="1">0.04</MSR>
  <MSR LABEL="Height" M="1">0.05</MSR>
  <MSR LABEL="Module" M="1">0.004</MSR>
</PML>
