# The walking cat (docs/model.md, "The walking model"; the study behind it:
# docs/history/walking-study.md): the reference cat of cat.yaml with two changes the walking study
# found necessary, nothing else. Only the changes are written here; every other value is cat.yaml's
# (`base:` merges mappings key by key, docs/configuration.md, "Base files").
#  - the six anti-gravity muscles (BFA, VA, SF, SE, EE, WF) at twice their F_max: at standing
#    strength a trotting diagonal pair overloads them (one hind leg carrying 16-33 N let its knee
#    fold from 1.85 to 2.5 rad; part 2 of the study);
#  - every leg splayed 12 degrees outward (splay_deg): the feet stand about 4.4 cm further out than
#    the hips and shoulders, the stand-in for the hip/shoulder ab/adduction the sagittal-hinge legs
#    lack (without it every stepping cat rolled over within 3 s; part 3).
# configs/walk.yaml, slow.yaml and trot.yaml use it with params/optimized.yaml.
base: cat.yaml
name: cat_walking

legs:
  forelimb:
    splay_deg: 12  # leg plane tilted outward about x (docs/model.md, Body)
  hindlimb:
    splay_deg: 12

# F_max doubled; the PCSA in each comment is the one cat.yaml's F_max implies (PCSA x 25 N/cm^2).
# A doubled muscle is no longer a cat-sized PCSA: it stands for the strength the sagittal model
# needs, not for an anatomical measurement.
muscles:
  hindlimb:
    BFA: {f_max: 200.0}  # N; 2 x 100 N (cat.yaml: 4.0 cm^2)
    VA: {f_max: 440.0}   # N; 2 x 220 N (cat.yaml: 8.8 cm^2)
  forelimb:
    SF: {f_max: 160.0}  # N; 2 x 80 N (cat.yaml: 3.2 cm^2)
    SE: {f_max: 160.0}  # N; 2 x 80 N (cat.yaml: 3.2 cm^2)
    EE: {f_max: 180.0}  # N; 2 x 90 N (cat.yaml: 3.6 cm^2)
    WF: {f_max: 140.0}  # N; 2 x 70 N (cat.yaml: 2.8 cm^2)
