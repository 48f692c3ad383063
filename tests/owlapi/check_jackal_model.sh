#!/bin/sh
# A trained Jackal model's ontology files load in the OWL API (Protégé's loader): the shipped
# ontology and feature vocabulary, the expert rules, and the rules generated at training from
# the tree and the nominal envelopes. Each file's owl:imports resolve to the model's own files;
# every SWRL rule comes through whole (no body or head lost), the OWL API finds as many rules in
# each file as the bench does, and it leaves no triple unparsed (which Protégé would warn about).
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
ontology="$work/model/ontology"
base=http://faultbench.org/ontology/jackal
for file in jackal jackal_features expert_rules tree_rules envelope_rules; do
  result=$(java -cp "$classpath:$work/classes" LoadSwrlRules \
    --map "$base" "$ontology/jackal.ttl" --map "$base/features" "$ontology/jackal_features.ttl" \
    "$ontology/$file.ttl" 2> "$work/$file.log") \
    || { echo "$file.ttl: the OWL API could not load it"; cat "$work/$file.log"; exit 1; }
  ours=$("$faultbench" kb reason "$ontology/$file.ttl" | sed -n 's/.* \([0-9]*\) SWRL rules.*/\1/p')
  echo "$file.ttl: OWL API $result; the bench reads $ours rules"
  case "$result" in "rules $ours empty 0 axioms "*" unparsed 0") ;;
    *) echo "$file.ttl: expected $ours whole rules and no unparsed triple"; exit 1 ;; esac
done
