#!/bin/sh
# A trained Jackal model's ontology files load in the OWL API (Protégé's loader): the shipped
# ontology and feature vocabulary, the expert rules, and the rules generated at training from
# the tree and the nominal envelopes. Each file's owl:imports resolve to the model's own files
# through the catalog beside them (catalog-v001.xml, as Protégé resolves them); every SWRL rule
# comes through whole (no body or head lost), the OWL API finds as many rules in each file as the
# bench does, it leaves no triple unparsed (which Protégé would warn about), and each file with
# its imports is in the OWL 2 DL profile, SWRL aside. The shipped ontologies are checked the same
# way through their own catalog (kb/ontologies/catalog-v001.xml).
# Usage: check_jackal_model.sh FAULTBENCH SCENARIO_DIR WORK_DIR
set -eu
faultbench=$1 scenarios=$2 work=$3
classpath="/usr/share/java/*"
rm -rf "$work" && mkdir -p "$work/classes"
cat > "$work/tiny.yaml" <<YAML
name: tiny
scenario_dir: $scenarios
scenarios: [baseline_jackal, lidarIntercept_jackal, flatyre_jackal]
duration: 12
training: {seeds: [1], onsets: [{time: 6}]}
evaluation: {seeds: [2]}
algorithms: [j48]
YAML
"$faultbench" train "$work/tiny.yaml" --out "$work/model" -q > /dev/null
javac -nowarn -d "$work/classes" -cp "$classpath" "$(dirname "$0")/LoadSwrlRules.java"
check() {  # DIR FILE: the file of DIR, its imports through DIR's catalog
  result=$(java -cp "$classpath:$work/classes" LoadSwrlRules --require-dl \
    --catalog "$1/catalog-v001.xml" "$1/$2.ttl" 2> "$work/$2.log") \
    || { echo "$1/$2.ttl: the OWL API could not load it"; cat "$work/$2.log"; exit 1; }
  ours=$("$faultbench" kb reason "$1/$2.ttl" | sed -n 's/.* \([0-9]*\) SWRL rules.*/\1/p')
  echo "$1/$2.ttl: OWL API $result; the bench reads $ours rules"
  case "$result" in "rules $ours empty 0 axioms "*" unparsed 0 dl 0") ;;
    *) cat "$work/$2.log"
       echo "$2.ttl: expected $ours whole rules, no unparsed triple, no OWL 2 DL violation"
       exit 1 ;; esac
}
shipped="$(dirname "$scenarios")/kb/ontologies"
for file in jackal jackal_features expert_rules; do check "$shipped" "$file"; done
for file in jackal jackal_features expert_rules tree_rules envelope_rules; do
  check "$work/model/ontology" "$file"
done
