// Loads ontology files with the OWL API (the library Protégé loads files with) and prints, per
// file, its SWRL rules, how many of them lost their body or head, and its axiom count.

import java.io.File;
import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.model.AxiomType;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.SWRLRule;

public class LoadSwrlRules {
  public static void main(String[] files) throws Exception {
    for (String file : files) {
      OWLOntology ontology =
          OWLManager.createOWLOntologyManager().loadOntologyFromOntologyDocument(new File(file));
      int rules = 0;
      int empty = 0;
      for (SWRLRule rule : ontology.getAxioms(AxiomType.SWRL_RULE)) {
        ++rules;
        if (rule.getBody().isEmpty() || rule.getHead().isEmpty()) ++empty;
      }
      System.out.println(
          "rules " + rules + " empty " + empty + " axioms " + ontology.getAxiomCount());
    }
  }
}
