import sys; import os; sys.path.insert(0,os.path.dirname(os.path.abspath(__file__))); from decomp import *
d=get(sys.argv[1]); P,O=params(sys.argv[2]); t=d['t']
keys=['const','F_A','roll','roll_rate','pitch','pitch_rate','post_L','post_V']
for leg in ['LF','RF']:
    T=ee_terms(d,P,leg); st=(d[leg+'_swing_law']<0.5)&(t>=2)
    raw=sum(T[k] for k in keys)
    print(leg,'EE stance law, all stance samples: mean stim %.3f, fraction at floor 0.01: %.2f, at 1: %.2f'%(d[leg+'_EE_stim'][st].mean(),np.mean(d[leg+'_EE_stim'][st]<=0.0101),np.mean(d[leg+'_EE_stim'][st]>=0.999)))
    print('   term means (sd):',' '.join('%s %.2f(%.2f)'%(k,T[k][st].mean(),T[k][st].std()) for k in keys))
    ev=[e for e in liftoffs(d,leg) if e[2] and d[leg+'_swing_law'][e[0]]<0.5]
    idx=np.unique(np.concatenate([np.arange(i-30,i) for i,j,s in ev]))
    idx=idx[st[idx]]
    print('   30 ms before %d stance-law short lift-offs: stim %.3f;'%(len(ev),d[leg+'_EE_stim'][idx].mean()),' '.join('%s %.2f'%(k,T[k][idx].mean()) for k in keys))
