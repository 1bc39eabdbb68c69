import sys, yaml, numpy as np
import os; sys.path.insert(0,os.path.dirname(os.path.abspath(__file__)))
out,lab=sys.argv[1],sys.argv[2]
s=yaml.safe_load(open(out+'/summary.yaml'))
d=s['duty_factor'];c=s['foot_clearance'];sl=s['short_liftoffs'];sw=s['swing_duration']
line='%-22s v=%.3f cyc=%.3f fell=%s t=%.1f ph=%.3f duty=%s clr=%s sw=%s short=%s fwd=%.2f'%(lab,s['steady_speed'],s.get('cycle',0),s['fell'],s['t_stop'],s.get('phase_error_max',9),
 ' '.join('%.2f'%d[k] for k in d),' '.join('%.1f'%(1000*c[k]) for k in c),' '.join('%.2f'%sw[k] for k in sw),' '.join(str(sl[k]) for k in sl),s['forward_window_fraction'])
# chatter index: fraction of 5 ms steps in the stance law with |dS|>0.5 (LF,RF SF EF EE WF WE)
try:
    from ts import load
    ts=load(out+'/timeseries.csv'); t=ts['t']; m=t>=2.0
    ch=[]
    for leg in ['LF','RF','LH','RH']:
        st=(ts[leg+'_swing_law']<0.5)&m
        mus=['SF','SE','EF','EE','WF','WE'] if leg[1]=='F' else ['IP','BFA','BFP','VA']
        jumps=np.zeros(len(t),bool)
        for mu in mus:
            x=ts['%s_%s_stim'%(leg,mu)]; jumps[1:]|=np.abs(np.diff(x))>0.5
        ch.append(100*np.mean(jumps[st]) if st.any() else 0)
    line+=' stimjump%%=%s'%' '.join('%.0f'%x for x in ch)
except Exception as e:
    line+=' (no ts: %s)'%e
print(line)
