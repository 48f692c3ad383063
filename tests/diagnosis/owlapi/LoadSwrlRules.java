// Loads ontology files with the OWL API (the library Protégé loads and saves files with) and
// prints, per file, its SWRL rules, how many of them lost their body or head, and its axiom
// count. With --save DIR it also saves the first file as the OWL API does, as DIR/owlapi.owl
// (RDF/XML) and DIR/owlapi.ttl (Turtle), for reading back.

import java.io.File;
import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.formats.RDFXMLDocumentFormat;
import org.semanticweb.owlapi.formats.TurtleDocumentFormat;
import org.semanticweb.owlapi.model.AxiomType;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.model.SWRLRule;

public class LoadSwrlRules {
  public static void main(String[] args) throws Exception {
    String saveDir = null;
    int first = 0;
    if (args.length > 1 && args[0].equals("--save")) {
      saveDir = args[1];
      first = 2;
    }
    for (int i = first; i < args.length; ++i) {
      OWLOntologyManager manager = OWLManager.createOWLOntologyManager();
      OWLOntology ontology = manager.loadOntologyFromOntologyDocument(new File(args[i]));
      int rules = 0;
      int empty = 0;
      for (SWRLRule rule : ontology.getAxioms(AxiomType.SWRL_RULE)) {
        ++rules;
        if (rule.getBody().isEmpty() || rule.getHead().isEmpty()) ++empty;
      }
      System.out.println(
          "rules " + rules + " empty " + empty + " axioms " + ontology.getAxiomCount());
      if (saveDir != null && i == first) {
        manager.saveOntology(ontology, new RDFXMLDocumentFormat(),
            IRI.create(new File(saveDir, "owlapi.owl")));
        manager.saveOntology(ontology, new TurtleDocumentFormat(),
            IRI.create(new File(saveDir, "owlapi.ttl")));
      }
    }
  }
}
