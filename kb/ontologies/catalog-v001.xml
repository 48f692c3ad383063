<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<catalog prefer="public" xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
  <uri name="http://faultbench.org/ontology/jackal" uri="jackal.ttl"/>
  <uri name="http://faultbench.org/ontology/jackal/features" uri="jackal_features.ttl"/>
  <uri name="http://faultbench.org/ontology/jackal/expert" uri="expert_rules.ttl"/>
</catalog>
